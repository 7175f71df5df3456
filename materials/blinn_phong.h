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
// Photons scatter with the adjoint BSDF f(wi, wo), as for Phong (phong.h).
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]); kd is the diffuse
// albedo of diffuse_glossy_mixture.h, ks one of:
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
// Sampling: the course's mixture (diffuse_glossy_mixture.h) with q2 = mean of
// ks times the glossy albedo at normal incidence per unit ks (1 normalized,
// 8 pi (1 - 2^{-(n+2)/2}) / (n + 2) raw); the glossy lobe draws H with density
// (n + 1) / (2 pi) (N . H)^n and reflects wo about it (HalfVectorCosinePowerLobe
// in glossy_lobe.h). q1 + q2 > 1 is possible here (both scaled to sum to 1).

#include <string>

#include "materials/diffuse_glossy_mixture.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

// Blinn-Phong's glossy lobe per unit ks, (N . H)^n / (N . Ψ) times the
// course's k_s per unit ks, sampled through H.
struct BlinnPhongLobe : HalfVectorCosinePowerLobe {
  using HalfVectorCosinePowerLobe::HalfVectorCosinePowerLobe;
  static constexpr bool kReciprocal = false;  // the 1 / (N . Ψ) factor
  double value(const glm::dvec3& o, const glm::dvec3& i) const;
};

extern template class DiffuseGlossyMixture<BlinnPhongLobe>;  // instantiated in blinn_phong.cpp

class BlinnPhong final : public DiffuseGlossyMixture<BlinnPhongLobe> {
 public:
  // Throws std::invalid_argument ("blinn_phong: ...") for kd or ks outside
  // [0, 1] anywhere in 360-830 nm, or n negative, NaN, infinite or above 1e6.
  BlinnPhong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  // "blinn_phong (original; not reciprocal, not energy conserving; kd ..., ks ..., n ..., normalized|raw)"
  std::string describe() const override;
};

}  // namespace candela
