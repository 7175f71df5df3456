#pragma once
// The original Phong model, in the form of the course (global-illumination
// lecture, "Модель Фонга"; Phong 1975 written as a BRDF):
//
//   f(Ψ <-> Θ) = k_s (R . Θ)^n / (N . Ψ) + k_d,    R = 2 (N . Ψ) N - Ψ,
//
// with Ψ = wi (toward the light) and Θ = wo (toward the viewer), as in
// L(x -> Θ) = ∫ L(x <- Ψ) f cos(N, Ψ) dω_Ψ. Kept for faithfulness to the
// course: it is NOT reciprocal (the 1 / (N . Ψ) factor) and NOT energy
// conserving (lit from a grazing wi it reflects ~1 / cos(wi) times the
// incident power); use ModifiedPhong for a physically plausible Phong lobe.
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]):
//  * kd is the diffuse albedo rho_d: the diffuse term is kd / pi (the
//    course's k_d = rho_d / pi).
//  * normalized (default): ks is the glossy albedo seen from the normal,
//    ∫ f_s(wo = N, wi) cos(wi) dwi = ks, i.e. the course's
//    k_s = ks (n + 1) / (2 pi) (the integral of (R . N)^n over the hemisphere
//    of wi is 2 pi / (n + 1)). Seen from any wo the glossy albedo (the
//    integral the path tracer estimates) is at most ks, so sample weights stay
//    below kd + ks; kd + ks <= 1 is not required (the model conserves nothing).
//  * raw: ks is the course's k_s itself, the peak value of (N . Ψ) f_s, in sr^-1.
//
// The 1 / (N . Ψ) is evaluated as 1 / max(N . Ψ, 1e-7): finite at grazing
// incidence.
//
// Sampling (lecture, "Вторичное освещение - 7, 8"): the diffuse lobe with
// probability q1 = mean of kd over the path's wavelengths, cosine weighted;
// the glossy lobe with q2 = mean of ks times the largest glossy albedo per
// unit ks (1 normalized, 2 pi / (n + 1) raw), sampled proportional to
// cos^n around the mirror direction of wo (R(Ψ) . Θ = Ψ . R(Θ)), so the
// glossy weight is constant; otherwise absorbed (nullopt). Glossy directions
// below the surface are absorbed too. pdf() is the mixture q1 p1 + q2 p2.
// If q1 + q2 > 1 (possible here) both are scaled to sum to 1.

#include "materials/bsdf.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

class Phong final : public Bsdf {
 public:
  // Throws std::invalid_argument ("phong: ...") for kd or ks outside [0, 1]
  // anywhere in 360-830 nm, or n negative, NaN, infinite or above 1e6.
  Phong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  // For particles (photons): the model is not reciprocal, so the particle
  // scatters with the adjoint BSDF f*(wo, wi) = f(wi, wo) (Veach 1997, "Robust Monte Carlo methods for light transport
  // simulation", ch. 3 and 5): the same lobes and densities as sample() (the glossy lobe is symmetric in the two
  // directions' roles up to the 1 / cos factor, which is constant for a given wo), with f = eval(wi, wo).
  std::optional<BsdfSample> sample_importance(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                              SampledWavelengths& lambda) const override;
  // "phong (original; not reciprocal, not energy conserving; kd ..., ks ..., n ..., normalized|raw)"
  std::string describe() const override;

 private:
  // The glossy lobe per unit ks and its sampling density, for wo = o, wi = i in the upper frame.
  double glossy(const glm::dvec3& o, const glm::dvec3& i) const;
  double glossy_pdf(const glm::dvec3& o, const glm::dvec3& i) const;
  LobeProbabilities probabilities(const SampledSpectrum& kd, const SampledSpectrum& ks) const;

  Spectrum kd_, ks_;
  double n_;
  bool normalized_;
  double scale_;          // the course's k_s per unit ks
  double glossy_energy_;  // the largest glossy albedo per unit ks
};

}  // namespace candela
