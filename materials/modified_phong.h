#pragma once
// The modified Phong model of the course (global-illumination lecture,
// "Вторичное освещение - 6"; Lewis 1994, "Making shaders more physically
// plausible"; Lafortune & Willems 1994):
//
//   f(Ψ <-> Θ) = k_d + k_s cos^n(Ψ, Θ_s),   Θ_s the mirror direction of Θ,
//
// reciprocal (cos(Ψ, Θ_s) = cos(Ψ_s, Θ)) and, normalized, energy conserving.
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]); kd is the diffuse
// albedo of diffuse_glossy_mixture.h, ks one of:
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
// Sampling: the course's mixture (diffuse_glossy_mixture.h; its q1 = mean of
// kd is the course's q1 = pi k_d) with q2 = mean of ks times 1 (normalized)
// or 2 pi / (n + 2) (raw: the course's q2 = 2 pi k_s / (n + 2)); the glossy
// lobe is drawn proportional to cos^n around the mirror direction of wo.

#include <string>

#include "materials/diffuse_glossy_mixture.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

// The modified Phong glossy lobe per unit ks, cos^n(Ψ, Θ_s) times the lobe's
// peak per unit ks, sampled around Θ_s = R(wo).
struct ModifiedPhongLobe : MirrorCosinePowerLobe {
  using MirrorCosinePowerLobe::MirrorCosinePowerLobe;
  static constexpr bool kReciprocal = true;
  double value(const glm::dvec3& o, const glm::dvec3& i) const;
};

extern template class DiffuseGlossyMixture<ModifiedPhongLobe>;  // instantiated in modified_phong.cpp

class ModifiedPhong final : public DiffuseGlossyMixture<ModifiedPhongLobe> {
 public:
  // Throws std::invalid_argument ("modified_phong: ...") for kd or ks outside
  // [0, 1] anywhere in 360-830 nm, n negative, NaN, infinite or above 1e6,
  // or (normalized) kd + ks > 1 at some wavelength.
  ModifiedPhong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  // "modified_phong (reciprocal, energy conserving; kd ..., ks ..., n ..., normalized)" or
  // "modified_phong (reciprocal, raw: energy not checked; ...)"
  std::string describe() const override;
};

}  // namespace candela
