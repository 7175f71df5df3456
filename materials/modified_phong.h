#pragma once
// The modified Phong model of the course (global-illumination lecture,
// "Вторичное освещение - 6"; Lewis 1994, "Making shaders more physically
// plausible"; Lafortune & Willems 1994):
//
//   f(Ψ <-> Θ) = k_d + k_s cos^n(Ψ, Θ_s),   Θ_s the mirror direction of Θ,
//
// reciprocal (cos(Ψ, Θ_s) = cos(Ψ_s, Θ)) and, normalized, energy conserving.
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]):
//  * kd is the diffuse albedo rho_d: the diffuse term is kd / pi (the
//    course's k_d = rho_d / pi).
//  * normalized (default): f = kd / pi + ks (n + 2) / (2 pi) cos^n, so ks is
//    the glossy albedo at normal incidence (∫ cos^n cos dω = 2 pi / (n + 2)
//    over the hemisphere), which is the largest over all incidences
//    (Lafortune & Willems 1994; the tests check it), and
//    kd + ks <= 1 is exactly the energy condition: checked at load over
//    360-830 nm at 1 nm.
//  * raw: f = kd / pi + ks cos^n with ks the course's k_s, the lobe's peak in
//    sr^-1. Energy is conserved iff kd + 2 pi ks / (n + 2) <= 1, which is NOT
//    checked (describe() says "raw").
//
// Sampling (lecture, "Вторичное освещение - 7, 8"): the diffuse lobe with
// probability q1 = mean of kd over the path's wavelengths (the course's
// q1 = pi k_d), cosine weighted; the glossy lobe with q2 = mean of ks times
// the largest glossy albedo per unit ks (1 normalized; 2 pi / (n + 2) raw:
// the course's q2 = 2 pi k_s / (n + 2)), sampled proportional to cos^n around
// the mirror direction of wo; otherwise absorbed (nullopt), as are glossy
// directions below the surface. pdf() is the mixture q1 p1 + q2 p2. For raw
// parameters with q1 + q2 > 1 both are scaled to sum to 1.

#include "materials/bsdf.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

class ModifiedPhong final : public Bsdf {
 public:
  // Throws std::invalid_argument ("modified_phong: ...") for kd or ks outside
  // [0, 1] anywhere in 360-830 nm, n negative, NaN, infinite or above 1e6,
  // or (normalized) kd + ks > 1 at some wavelength.
  ModifiedPhong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  // "modified_phong (reciprocal, energy conserving; kd ..., ks ..., n ..., normalized)" or
  // "modified_phong (reciprocal, raw: energy not checked; ...)"
  std::string describe() const override;

 private:
  // The glossy lobe per unit ks and its sampling density, for wo = o, wi = i in the upper frame.
  double glossy(const glm::dvec3& o, const glm::dvec3& i) const;
  double glossy_pdf(const glm::dvec3& o, const glm::dvec3& i) const;
  LobeProbabilities probabilities(const SampledSpectrum& kd, const SampledSpectrum& ks) const;

  Spectrum kd_, ks_;
  double n_;
  bool normalized_;
  double scale_;          // the lobe's peak value per unit ks
  double glossy_energy_;  // the largest glossy albedo per unit ks
};

}  // namespace candela
