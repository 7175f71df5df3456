#include "materials/modified_phong.h"

#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>

#include "materials/glossy_lobe.h"

namespace candela {
namespace {

constexpr const char* kModel = "modified_phong";

}  // namespace

ModifiedPhong::ModifiedPhong(Spectrum kd, Spectrum ks, double n, bool normalized)
    : kd_(std::move(kd)), ks_(std::move(ks)), n_(n), normalized_(normalized) {
  check_unit_spectrum(kModel, "kd", kd_);
  check_unit_spectrum(kModel, "ks", ks_);
  check_exponent(kModel, "n", n_);
  // Glossy albedo at normal incidence per unit k_s: ∫ cos^n cos dω = 2 pi / (n + 2)
  // (the course's q2 = 2 pi k_s / (n + 2)).
  const double albedo_per_course_ks = 2.0 * std::numbers::pi / (n_ + 2.0);
  scale_ = normalized_ ? 1.0 / albedo_per_course_ks : 1.0;
  glossy_energy_ = normalized_ ? 1.0 : albedo_per_course_ks;
  if (normalized_) check_energy(kModel, "kd + ks", kd_, ks_);
}

double ModifiedPhong::glossy(const glm::dvec3& o, const glm::dvec3& i) const {
  // k_s cos^n(Ψ, Θ_s) (lecture, "Вторичное освещение - 6"), k_s = scale_ ks.
  return scale_ * cosine_power(mirror_cosine(o, i), n_);
}

double ModifiedPhong::glossy_pdf(const glm::dvec3& o, const glm::dvec3& i) const {
  // (n + 1) / (2 pi) cos^n(wi, Θ_s) (Lafortune & Willems 1994).
  return cosine_power_pdf(mirror_cosine(o, i), n_);
}

SampledSpectrum ModifiedPhong::eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return SampledSpectrum(0.0f);
  const bool flip = wo.z < 0.0f;  // both sides reflect (bsdf.h)
  return diffuse_plus_glossy(kd_.sample(lambda), ks_.sample(lambda),
                             glossy(upper_frame(wo, flip), upper_frame(wi, flip)));
}

float ModifiedPhong::pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return 0.0f;
  const bool flip = wo.z < 0.0f;
  const glm::dvec3 o = upper_frame(wo, flip), i = upper_frame(wi, flip);
  return mixture_pdf(probabilities(kd_.sample(lambda), ks_.sample(lambda)), i.z, glossy_pdf(o, i));
}

std::optional<BsdfSample> ModifiedPhong::sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                                SampledWavelengths& lambda) const {
  if (wo.z == 0.0f) return std::nullopt;
  const bool flip = wo.z < 0.0f;
  const glm::dvec3 o = upper_frame(wo, flip);
  const SampledSpectrum kd = kd_.sample(lambda), ks = ks_.sample(lambda);
  const LobeProbabilities q = probabilities(kd, ks);
  glm::dvec3 i;
  if (u_lobe < q.diffuse) {
    i = sample_cosine_hemisphere_d(u);
  } else if (u_lobe < q.diffuse + q.glossy) {
    i = sample_cosine_power({-o.x, -o.y, o.z}, n_, u);  // around Θ_s = R(wo)
  } else {
    return std::nullopt;  // absorbed (q3)
  }
  if (!(i.z > 0.0)) return std::nullopt;  // below the surface: absorbed
  BsdfSample s;
  s.wi = caller_frame(i, flip);
  // pdf and f of the float direction returned, exactly as pdf() and eval() compute them.
  const glm::dvec3 i_returned = upper_frame(s.wi, flip);
  if (!(i_returned.z > 0.0)) return std::nullopt;
  s.pdf = mixture_pdf(q, i_returned.z, glossy_pdf(o, i_returned));
  if (!(s.pdf > 0.0f)) return std::nullopt;
  s.f = diffuse_plus_glossy(kd, ks, glossy(o, i_returned));  // the full BSDF: weight() is the mixture estimator
  return s;
}

LobeProbabilities ModifiedPhong::probabilities(const SampledSpectrum& kd, const SampledSpectrum& ks) const {
  // q1 = mean kd over the path's wavelengths, q2 = mean ks times the largest glossy albedo per unit ks.
  return lobe_probabilities(kd.average(), ks.average() * glossy_energy_);
}

std::string ModifiedPhong::describe() const {
  std::ostringstream d;
  d << "modified_phong (reciprocal, " << (normalized_ ? "energy conserving" : "raw: energy not checked") << "; kd "
    << kd_.describe() << ", ks " << ks_.describe() << ", n " << n_ << ", " << (normalized_ ? "normalized" : "raw")
    << ")";
  return d.str();
}

}  // namespace candela
