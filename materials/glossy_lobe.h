#pragma once
// Building blocks shared by the glossy reflection models (phong.h,
// blinn_phong.h, modified_phong.h, modified_blinn_phong.h, ward.h,
// lafortune.h); not a model itself.
//
//  * The two-sided convention of bsdf.h: when wo.z < 0 the frame is mirrored
//    (z -> -z), so every model is written for wo.z > 0 only.
//  * cos^n lobes: the lobe max(0, c)^n and the exact sampling of the density
//    (n + 1) / (2 pi) cos^n around an axis (Lafortune & Willems 1994, "Using
//    the modified Phong reflectance model for physically based rendering",
//    KU Leuven report CW 197).
//  * The course's choice between the diffuse lobe, the glossy lobe and
//    absorption (global-illumination lecture, "Вторичное освещение - 7, 8":
//    probabilities q1, q2, q3 = 1 - q1 - q2).
//  * Load-time parameter checks with messages naming the model.
//
// Internally the models compute in double and return float; results that
// would overflow float are clamped to its largest finite value.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <numbers>
#include <string>

#include "spectral/sampled_spectrum.h"
#include "spectral/spectrum.h"

namespace candela {

// w with z negated when flip (wo.z < 0), in double.
inline glm::dvec3 upper_frame(const glm::vec3& w, bool flip) {
  return {static_cast<double>(w.x), static_cast<double>(w.y),
          flip ? -static_cast<double>(w.z) : static_cast<double>(w.z)};
}
// Back to the caller's frame, in float. Out of line on purpose: inlined next
// to upper_frame(), GCC 12.2 at -O2 (SLP vectorisation) dropped the float
// rounding of the round trip caller_frame -> upper_frame in lafortune.cpp, so
// sample() evaluated its pdf at the unrounded direction (1e-7 relative off
// pdf(); clang, -O1 and -fno-tree-slp-vectorize round correctly).
glm::vec3 caller_frame(const glm::dvec3& w, bool flip);

// The cosine between b and the mirror image of a about the normal z,
// R(a) . b = a.z b.z - a.x b.x - a.y b.y: symmetric in a and b term by term
// (so reciprocal models stay reciprocal to the last bit). Law of reflection:
// R = 2 (N . a) N - a (lecture, "Модель Фонга").
inline double mirror_cosine(const glm::dvec3& a, const glm::dvec3& b) { return a.z * b.z - a.x * b.x - a.y * b.y; }

// max(0, c)^n, with the lobe taken as the cap c > 0 also for n = 0 (so the
// sampler below covers exactly its support).
double cosine_power(double c, double n);

// A direction with density (n + 1) / (2 pi) cos^n(angle to axis) on the
// hemisphere around the unit axis: cos = (1 - u0)^(1 / (n + 1)), phi = 2 pi u1
// (Lafortune & Willems 1994). Accurate for n up to 1e6 (computed with
// log / expm1, so 1 - cos^2 does not cancel).
glm::dvec3 sample_cosine_power(const glm::dvec3& axis, double n, const glm::vec2& u);
// Its density at a direction whose cosine to the axis is c.
double cosine_power_pdf(double c, double n);

// Cosine-weighted hemisphere around +z, in double (pdf cos / pi).
glm::dvec3 sample_cosine_hemisphere_d(const glm::vec2& u);

// Clamp to float's largest finite value (and 0 for negative or NaN input,
// which the models never produce but a caller must never see).
float to_finite_float(double x);

// The course's lobe probabilities: q1 for the diffuse lobe, q2 for the glossy
// lobe(s), 1 - q1 - q2 absorbed. When a non-conserving parameter set makes
// q1 + q2 > 1 both are scaled so that q1 + q2 = 1 (no absorption).
struct LobeProbabilities {
  double diffuse = 0.0;
  double glossy = 0.0;
};
LobeProbabilities lobe_probabilities(double diffuse_energy, double glossy_energy);

// The pieces every diffuse + glossy model assembles, written once so that
// sample() and eval() / pdf() give bit-identical values:
// f = kd / pi + ks f_glossy, and pdf = q1 cos(wi) / pi + q2 p_glossy.
inline SampledSpectrum diffuse_plus_glossy(const SampledSpectrum& kd, const SampledSpectrum& ks, double glossy) {
  return kd * std::numbers::inv_pi_v<float> + ks * to_finite_float(glossy);
}
inline float mixture_pdf(const LobeProbabilities& q, double cos_wi, double glossy_pdf) {
  return to_finite_float(q.diffuse * cos_wi * std::numbers::inv_pi + q.glossy * glossy_pdf);
}

// Load-time checks; every message starts with "<model>: ".
// A reflectance spectrum in [0, 1] at 1 nm over [kLambdaMin, kLambdaMax].
void check_unit_spectrum(const std::string& model, const std::string& name, const Spectrum& s);
// A finite exponent in [0, 1e6].
void check_exponent(const std::string& model, const std::string& name, double n);
// kd + scale * ks <= 1 at 1 nm over [kLambdaMin, kLambdaMax]; the message reads
// "<model>: <label> = <value> at <nm> nm exceeds 1 (energy conservation)".
void check_energy(const std::string& model, const std::string& label, const Spectrum& kd, const Spectrum& ks,
                  double scale = 1.0);

// The largest exponent accepted: beyond it the lobe is narrower than what a
// float direction resolves.
inline constexpr double kMaxExponent = 1e6;

}  // namespace candela
