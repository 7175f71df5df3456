#pragma once
// The modified Blinn-Phong model of the course (global-illumination lecture,
// "Модифицированная модель Блинна-Фонга"):
//
//   f(Ψ <-> Θ) = k_s (N . H)^n + k_d,    H = (Ψ + Θ) / |Ψ + Θ|,
//
// reciprocal (H is symmetric in Ψ and Θ) and, normalized, energy conserving.
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]); kd is the diffuse
// albedo of diffuse_glossy_mixture.h, ks one of:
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
// Sampling: the course's mixture (diffuse_glossy_mixture.h) with q2 = mean of
// ks times 1 (normalized) or A(n) (raw); the glossy lobe draws H with density
// (n + 1) / (2 pi) (N . H)^n and reflects wo about it, as Blinn-Phong
// (HalfVectorCosinePowerLobe in glossy_lobe.h).

#include <string>

#include "materials/diffuse_glossy_mixture.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

// The modified Blinn-Phong glossy lobe per unit ks, (N . H)^n times the
// lobe's peak per unit ks, sampled through H.
struct ModifiedBlinnPhongLobe : HalfVectorCosinePowerLobe {
  using HalfVectorCosinePowerLobe::HalfVectorCosinePowerLobe;
  static constexpr bool kReciprocal = true;
  double value(const glm::dvec3& o, const glm::dvec3& i) const;
};

extern template class DiffuseGlossyMixture<ModifiedBlinnPhongLobe>;  // instantiated in modified_blinn_phong.cpp

class ModifiedBlinnPhong final : public DiffuseGlossyMixture<ModifiedBlinnPhongLobe> {
 public:
  // Throws std::invalid_argument ("modified_blinn_phong: ...") for kd or ks
  // outside [0, 1] anywhere in 360-830 nm, n negative, NaN, infinite or above
  // 1e6, or (normalized) kd + ks > 1 at some wavelength.
  ModifiedBlinnPhong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  // "modified_blinn_phong (reciprocal, energy conserving; kd ..., ks ..., n ..., normalized)" or
  // "modified_blinn_phong (reciprocal, raw: energy not checked; ...)"
  std::string describe() const override;

  // A(n) above: the glossy albedo at normal incidence of (N . H)^n.
  static double normal_incidence_albedo(double n);
};

}  // namespace candela
