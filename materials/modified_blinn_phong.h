#pragma once
// The modified Blinn-Phong model of the course (global-illumination lecture,
// "Модифицированная модель Блинна-Фонга"):
//
//   f(Ψ <-> Θ) = k_s (N . H)^n + k_d,    H = (Ψ + Θ) / |Ψ + Θ|,
//
// reciprocal (H is symmetric in Ψ and Θ) and, normalized, energy conserving.
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]):
//  * kd is the diffuse albedo rho_d: the diffuse term is kd / pi (the
//    course's k_d = rho_d / pi).
//  * normalized (default): f = kd / pi + ks (N . H)^n / A(n) with A(n) the
//    exact glossy albedo at normal incidence per unit k_s, so ks is that
//    albedo. With wo = N: wi = 2 (N . H) H - N, cos(wi) = 2 cos^2 θ_H - 1,
//    dwi = 4 (wo . H) dH, wi above the surface iff θ_H < pi / 4, and with
//    u = cos θ_H, s = 2^{-1/2}:
//      A(n) = 2 pi ∫_0^{pi/4} cos^n (2 cos^2 - 1) 4 cos sin dθ
//           = 8 pi ∫_s^1 u^{n+1} (2 u^2 - 1) du
//           = 8 pi [2 (1 - 2^{-(n+4)/2}) / (n + 4) - (1 - 2^{-(n+2)/2}) / (n + 2)]
//    (A(0) = pi: Lambert; A(n) -> 8 pi n / ((n + 2)(n + 4)) for large n, the
//    exact form of the common (n + 8) / (8 pi) approximation of 1 / A). The
//    glossy albedo is largest at normal incidence (the tests check it over
//    n and incidence), so kd + ks <= 1 is the energy condition: checked at
//    load over 360-830 nm at 1 nm.
//  * raw: f = kd / pi + ks (N . H)^n with ks the course's k_s, the lobe's peak
//    in sr^-1. Energy is conserved iff kd + A(n) ks <= 1, which is NOT checked
//    (describe() says "raw").
//
// Sampling (lecture, "Вторичное освещение - 7, 8"): the diffuse lobe with
// probability q1 = mean of kd over the path's wavelengths, cosine weighted;
// the glossy lobe with q2 = mean of ks times the largest glossy albedo per
// unit ks (1 normalized, A(n) raw): H drawn with density
// (n + 1) / (2 pi) (N . H)^n, wi = 2 (wo . H) H - wo, pdf(wi) = pdf(H) / (4 (wo . H))
// (Walter et al. 2007, eq. 14); otherwise absorbed (nullopt), as are
// directions below the surface. pdf() is the mixture q1 p1 + q2 p2. For raw
// parameters with q1 + q2 > 1 both are scaled to sum to 1.

#include "materials/bsdf.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

class ModifiedBlinnPhong final : public Bsdf {
 public:
  // Throws std::invalid_argument ("modified_blinn_phong: ...") for kd or ks
  // outside [0, 1] anywhere in 360-830 nm, n negative, NaN, infinite or above
  // 1e6, or (normalized) kd + ks > 1 at some wavelength.
  ModifiedBlinnPhong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  // "modified_blinn_phong (reciprocal, energy conserving; kd ..., ks ..., n ..., normalized)" or
  // "modified_blinn_phong (reciprocal, raw: energy not checked; ...)"
  std::string describe() const override;

  // A(n) above: the glossy albedo at normal incidence of (N . H)^n.
  static double normal_incidence_albedo(double n);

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
