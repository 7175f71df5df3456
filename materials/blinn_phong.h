#pragma once
// The original Blinn-Phong model, in the form of the course
// (global-illumination lecture, "Модель Блинна-Фонга"; Blinn 1977):
//
//   f(Ψ <-> Θ) = k_s (N . H)^n / (N . Ψ) + k_d,    H = (Ψ + Θ) / |Ψ + Θ|,
//
// with Ψ = wi (toward the light) and Θ = wo (toward the viewer). Kept for
// faithfulness to the course: it is NOT reciprocal (the 1 / (N . Ψ) factor)
// and NOT energy conserving (lit from a grazing wi it reflects ~1 / cos(wi)
// times the incident power); use ModifiedBlinnPhong for a plausible lobe.
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]):
//  * kd is the diffuse albedo rho_d: the diffuse term is kd / pi (the
//    course's k_d = rho_d / pi).
//  * normalized (default): ks is the glossy albedo seen from the normal,
//    ∫ f_s(wo = N, wi) cos(wi) dwi = ks. With wo = N, wi = 2 (N . H) H - N,
//    dwi = 4 (wo . H) dH and wi above the surface iff theta_H < pi / 4:
//      ∫_{H+} (N . H)^n dwi = 2 pi ∫_0^{pi/4} cos^n 4 cos sin dθ
//                           = 8 pi (1 - 2^{-(n+2)/2}) / (n + 2),
//    so the course's k_s = ks (n + 2) / (8 pi (1 - 2^{-(n+2)/2})). The glossy
//    albedo seen from other wo is smaller (checked numerically in the tests),
//    so sample weights stay below kd + ks; kd + ks <= 1 is not required.
//  * raw: ks is the course's k_s itself, the peak value of (N . Ψ) f_s, in sr^-1.
//
// The 1 / (N . Ψ) is evaluated as 1 / max(N . Ψ, 1e-7): finite at grazing.
//
// Sampling (lecture, "Вторичное освещение - 7, 8"): the diffuse lobe with
// probability q1 = mean of kd over the path's wavelengths, cosine weighted;
// the glossy lobe with q2 = mean of ks times the glossy albedo at normal
// incidence per unit ks (1 normalized, 8 pi (1 - 2^{-(n+2)/2}) / (n + 2) raw):
// H drawn with density (n + 1) / (2 pi) (N . H)^n, wi = 2 (wo . H) H - wo,
// pdf(wi) = pdf(H) / (4 (wo . H)) (Walter et al. 2007, eq. 14 / pbrt 3rd ed.
// sec. 14.1.1); otherwise absorbed (nullopt), as are directions below the
// surface. pdf() is the mixture q1 p1 + q2 p2. If q1 + q2 > 1 both are scaled
// to sum to 1.

#include "materials/bsdf.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

class BlinnPhong final : public Bsdf {
 public:
  // Throws std::invalid_argument ("blinn_phong: ...") for kd or ks outside
  // [0, 1] anywhere in 360-830 nm, or n negative, NaN, infinite or above 1e6.
  BlinnPhong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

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
  // "blinn_phong (original; not reciprocal, not energy conserving; kd ..., ks ..., n ..., normalized|raw)"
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
  double glossy_energy_;  // the glossy albedo at normal incidence per unit ks
};

}  // namespace candela
