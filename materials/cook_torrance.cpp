#include "materials/cook_torrance.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "materials/fresnel.h"
#include "materials/hemisphere_sampling.h"
#include "materials/reflectance_check.h"

namespace candela {
namespace {

glm::vec3 mirror_z(const glm::vec3& w) { return {w.x, w.y, -w.z}; }

}  // namespace

CookTorrance::CookTorrance(MicrofacetType type, float alpha, IndexOfRefraction ior, Spectrum kd)
    : distribution_(type, alpha, "cook-torrance"), fresnel_(std::move(ior)), kd_(std::move(kd)) {
  check_reflectance(kd_, "cook-torrance kd");
  has_kd_ = kd_.max_value() > 0.0;
}

CookTorrance::CookTorrance(MicrofacetType type, float alpha, ComplexIor metal, Spectrum kd)
    : distribution_(type, alpha, "cook-torrance"), fresnel_(metal), kd_(std::move(kd)) {
  check_complex_ior(metal, "cook-torrance metal index");
  check_reflectance(kd_, "cook-torrance kd");
  has_kd_ = kd_.max_value() > 0.0;
}

CookTorrance::Indices CookTorrance::indices(const SampledWavelengths& lambda) const {
  Indices n;
  if (const auto* ior = std::get_if<IndexOfRefraction>(&fresnel_)) {
    n.eta = ior->sample(lambda);
  } else {
    const auto& m = std::get<ComplexIor>(fresnel_);
    n.eta = m.eta.sample(lambda);
    n.k = m.k.sample(lambda);
    n.conductor = true;
  }
  return n;
}

SampledSpectrum CookTorrance::Indices::fresnel(float c) const {
  return conductor ? fresnel_conductor(c, eta, k) : fresnel_dielectric(c, eta);
}

SampledSpectrum CookTorrance::eval_upper(const glm::vec3& wo, const glm::vec3& wi, const Indices& n,
                                         const SampledWavelengths& lambda) const {
  if (!(wo.z > 0.0f) || !(wi.z > 0.0f)) return SampledSpectrum(0.0f);
  const glm::vec3 h = glm::normalize(wo + wi);
  const float cos_oh = glm::dot(wo, h);
  SampledSpectrum f(0.0f);
  if (cos_oh > 0.0f) {
    // Torrance-Sparrow / Cook-Torrance specular term D G F / (4 cos_o cos_i) (Walter et al. 2007,
    // "Microfacet Models for Refraction through Rough Surfaces", the reflection BRDF), with
    // the height-correlated Smith G2 (Heitz 2014).
    const double dg = static_cast<double>(distribution_.d(h)) * distribution_.g2(wo, wi) /
                      (4.0 * static_cast<double>(wo.z) * static_cast<double>(wi.z));
    f = n.fresnel(cos_oh) * static_cast<float>(dg);
  }
  if (has_kd_) {
    // Fresnel-weighted Lambertian base kd / pi (1 - F(cos_o)) (1 - F(cos_i)) (Shirley et al. 1997).
    const SampledSpectrum one(1.0f);
    f += kd_.sample(lambda) * std::numbers::inv_pi_v<float> * (one - n.fresnel(wo.z)) * (one - n.fresnel(wi.z));
  }
  return f;
}

float CookTorrance::specular_probability(const glm::vec3& wo, const SampledWavelengths& lambda) const {
  if (!has_kd_) return 1.0f;
  // From the hero wavelength alone (any function of wo and lambda keeps the mixture pdf exact).
  const float c = std::abs(wo.z);
  float s;
  if (const auto* ior = std::get_if<IndexOfRefraction>(&fresnel_)) {
    s = fresnel_dielectric(c, static_cast<float>((*ior)(lambda[0])));
  } else {
    const auto& m = std::get<ComplexIor>(fresnel_);
    s = fresnel_conductor(c, static_cast<float>(m.eta(lambda[0])), static_cast<float>(m.k(lambda[0])));
  }
  const float d = static_cast<float>(kd_(lambda[0])) * (1.0f - s);
  const float p = s + d > 0.0f ? s / (s + d) : 0.5f;
  return std::clamp(p, 0.1f, 0.9f);
}

float CookTorrance::pdf_upper(const glm::vec3& wo, const glm::vec3& wi, float p_specular) const {
  if (!(wo.z > 0.0f) || !(wi.z > 0.0f)) return 0.0f;
  float p = 0.0f;
  if (p_specular > 0.0f) {
    const glm::vec3 h = glm::normalize(wo + wi);
    const float cos_oh = glm::dot(wo, h);
    // Change of variables from the micro-normal to the reflected direction: dwm/dwi = 1 / (4 |wo.h|)
    // (Walter et al. 2007, the reflection Jacobian).
    if (cos_oh > 0.0f) p += p_specular * distribution_.pdf_wm(wo, h) / (4.0f * cos_oh);
  }
  if (p_specular < 1.0f) p += (1.0f - p_specular) * cosine_hemisphere_pdf(wi.z);
  return p;
}

SampledSpectrum CookTorrance::eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return SampledSpectrum(0.0f);
  const Indices n = indices(lambda);
  return wo.z > 0.0f ? eval_upper(wo, wi, n, lambda) : eval_upper(mirror_z(wo), mirror_z(wi), n, lambda);
}

float CookTorrance::pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return 0.0f;
  const float p = specular_probability(wo, lambda);
  return wo.z > 0.0f ? pdf_upper(wo, wi, p) : pdf_upper(mirror_z(wo), mirror_z(wi), p);
}

std::optional<BsdfSample> CookTorrance::sample(const glm::vec3& wo_in, float u_lobe, const glm::vec2& u,
                                               SampledWavelengths& lambda) const {
  if (wo_in.z == 0.0f) return std::nullopt;
  const bool flip = wo_in.z < 0.0f;
  const glm::vec3 wo = flip ? mirror_z(wo_in) : wo_in;
  const Indices n = indices(lambda);
  const float p = specular_probability(wo, lambda);
  glm::vec3 wi;
  if (u_lobe < p) {
    const glm::vec3 h = distribution_.sample_wm(wo, u);
    // Mirror reflection about the micro-normal: wi = 2 (wo.h) h - wo.
    wi = 2.0f * glm::dot(wo, h) * h - wo;
  } else {
    wi = sample_cosine_hemisphere(u);
  }
  if (!(wi.z > 0.0f)) return std::nullopt;  // below the macro-surface: absorbed (the pdf integrates to less than 1)
  BsdfSample s;
  s.pdf = pdf_upper(wo, wi, p);
  if (!(s.pdf > 0.0f) || !std::isfinite(s.pdf)) return std::nullopt;
  s.f = eval_upper(wo, wi, n, lambda);
  s.wi = flip ? mirror_z(wi) : wi;
  return s;
}

std::string CookTorrance::describe() const {
  std::string s = "cook-torrance (" + distribution_.describe() + ", ";
  if (const auto* ior = std::get_if<IndexOfRefraction>(&fresnel_))
    s += "dielectric " + ior->describe();
  else
    s += "conductor eta " + std::get<ComplexIor>(fresnel_).eta.describe();
  if (has_kd_) s += ", kd " + kd_.describe();
  return s + ")";
}

}  // namespace candela
