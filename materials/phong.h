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
// Photons therefore scatter with the adjoint BSDF f(wi, wo)
// (DiffuseGlossyMixture::sample_importance, after Veach 1997, ch. 3 and 5).
//
// Parameters (both spectra in [0, 1], n in [0, 1e6]); kd is the diffuse
// albedo of diffuse_glossy_mixture.h, ks one of:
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
// Sampling: the course's mixture (diffuse_glossy_mixture.h) with
// q2 = mean of ks times 1 (normalized) or 2 pi / (n + 1) (raw); the glossy
// lobe is drawn proportional to cos^n around the mirror direction of wo
// (R(Ψ) . Θ = Ψ . R(Θ)), so the glossy weight is constant. q1 + q2 > 1 is
// possible here (both are then scaled to sum to 1).

#include <string>

#include "materials/diffuse_glossy_mixture.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

// Phong's glossy lobe per unit ks, (R(Ψ) . Θ)^n / (N . Ψ) times the course's
// k_s per unit ks, sampled around R(wo).
struct PhongLobe : MirrorCosinePowerLobe {
  using MirrorCosinePowerLobe::MirrorCosinePowerLobe;
  static constexpr bool kReciprocal = false;  // the 1 / (N . Ψ) factor
  double value(const glm::dvec3& o, const glm::dvec3& i) const;
};

extern template class DiffuseGlossyMixture<PhongLobe>;  // instantiated in phong.cpp

class Phong final : public DiffuseGlossyMixture<PhongLobe> {
 public:
  // Throws std::invalid_argument ("phong: ...") for kd or ks outside [0, 1]
  // anywhere in 360-830 nm, or n negative, NaN, infinite or above 1e6.
  Phong(Spectrum kd, Spectrum ks, double n, bool normalized = true);

  // "phong (original; not reciprocal, not energy conserving; kd ..., ks ..., n ..., normalized|raw)"
  std::string describe() const override;
};

}  // namespace candela
