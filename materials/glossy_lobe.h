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
//    probabilities q1, q2, q3 = 1 - q1 - q2), assembled by
//    DiffuseGlossyMixture (diffuse_glossy_mixture.h).
//  * The course's cos^n glossy lobes as lobes of that mixture, in its two
//    parameterisations of k_s, sampled around the mirror direction (Phong,
//    modified Phong) or through the half vector (Blinn-Phong, modified
//    Blinn-Phong); a model adds only the lobe's value.
//  * Load-time parameter checks with messages naming the model.
//
// Internally the models compute in double and return float; results that
// would overflow float are clamped to its largest finite value.

#include <glm/geometric.hpp>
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

// The pieces DiffuseGlossyMixture assembles, written once so that its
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

// The checks every cos^n model of the course makes first: kd and ks with
// check_unit_spectrum(), the exponent n with check_exponent().
void check_cosine_power_parameters(const std::string& model, const Spectrum& kd, const Spectrum& ks, double n);

// The largest exponent accepted: beyond it the lobe is narrower than what a
// float direction resolves.
inline constexpr double kMaxExponent = 1e6;

// Reflection of wo = o about the unit half vector h, 2 (o . h) h - o; the zero
// vector (a direction the mixture absorbs) when o is behind h (wo behind the
// microfacet). Walter et al. 2007 ("Microfacet models for refraction through
// rough surfaces"), eq. 14: pdf(wi) = pdf(h) / (4 (wo . h)).
inline glm::dvec3 reflect_about_half_vector(const glm::dvec3& o, const glm::dvec3& h) {
  const double o_dot_h = glm::dot(o, h);
  if (!(o_dot_h > 0.0)) return glm::dvec3(0.0);
  return 2.0 * o_dot_h * h - o;
}

// Guard of the 1 / (N . Ψ) factor of the course's original Phong and
// Blinn-Phong: it is evaluated as 1 / max(N . Ψ, 1e-7), finite at grazing incidence.
inline constexpr double kMinIncidentCosine = 1e-7;

// A cos^n glossy lobe of the course (phong.h, blinn_phong.h, modified_phong.h,
// modified_blinn_phong.h) in its two parameterisations, given A, the model's
// glossy albedo at normal incidence per unit of the course's k_s (the largest
// over all incidences for these lobes):
//  * normalized: ks is that albedo, so k_s = ks / A (scale = 1 / A) and the
//    largest glossy albedo per unit ks is 1;
//  * raw: ks is the course's k_s itself (scale = 1), the lobe's peak in sr^-1,
//    and the largest glossy albedo per unit ks is A.
// max_energy() is what DiffuseGlossyMixture multiplies the mean of ks by for q2.
struct CosinePowerLobe {
  CosinePowerLobe(double exponent, double albedo_per_course_ks, bool normalized_ks)
      : n(exponent),
        normalized(normalized_ks),
        scale(normalized_ks ? 1.0 / albedo_per_course_ks : 1.0),
        max_albedo(normalized_ks ? 1.0 : albedo_per_course_ks) {}
  double max_energy() const { return max_albedo; }

  double n;           // the exponent
  bool normalized;    // the parameterisation of ks
  double scale;       // the course's k_s per unit ks
  double max_albedo;  // the largest glossy albedo per unit ks
};

// "<model> (<claims>; kd ..., ks ..., n ..., normalized|raw)": describe() of a cos^n model.
std::string describe_cosine_power_model(const std::string& model, const std::string& claims, const Spectrum& kd,
                                        const Spectrum& ks, const CosinePowerLobe& lobe);

// Sampled proportional to cos^n around the mirror direction R(wo) of wo = o
// (Phong, modified Phong): the density (n + 1) / (2 pi) cos^n(wi, R(wo)) for
// wi = i (R(Ψ) . Θ = Ψ . R(Θ), so it is also cos^n(R(wi), wo)).
struct MirrorCosinePowerLobe : CosinePowerLobe {
  using CosinePowerLobe::CosinePowerLobe;
  glm::dvec3 sample(const glm::dvec3& o, const glm::vec2& u) const {
    return sample_cosine_power({-o.x, -o.y, o.z}, n, u);
  }
  double pdf(const glm::dvec3& o, const glm::dvec3& i) const { return cosine_power_pdf(mirror_cosine(o, i), n); }
};

// Sampled through the half vector (Blinn-Phong, modified Blinn-Phong): H drawn
// with density (n + 1) / (2 pi) (N . H)^n, wi = 2 (wo . H) H - wo, so
// pdf(wi) = pdf(H) / (4 (wo . H)) (Walter et al. 2007, eq. 14 / pbrt 3rd ed.
// sec. 14.1.1).
struct HalfVectorCosinePowerLobe : CosinePowerLobe {
  using CosinePowerLobe::CosinePowerLobe;
  glm::dvec3 sample(const glm::dvec3& o, const glm::vec2& u) const {
    return reflect_about_half_vector(o, sample_cosine_power({0.0, 0.0, 1.0}, n, u));
  }
  double pdf(const glm::dvec3& o, const glm::dvec3& i) const {
    const glm::dvec3 h = glm::normalize(o + i);
    const double o_dot_h = glm::dot(o, h);  // = |wo + wi| / 2 > 0 for wo, wi on the same side
    return o_dot_h > 0.0 ? cosine_power_pdf(h.z, n) / (4.0 * o_dot_h) : 0.0;
  }
};

}  // namespace candela
