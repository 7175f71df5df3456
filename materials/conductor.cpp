#include "materials/conductor.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "materials/fresnel.h"

namespace candela {
namespace {

ComplexIor checked(ComplexIor ior) {
  check_complex_ior(ior, "conductor");
  return ior;
}

MicrofacetDistribution checked_distribution(MicrofacetType type, float alpha) {
  return MicrofacetDistribution(type, alpha, "conductor");
}

}  // namespace

Conductor::Conductor(ComplexIor ior) : ior_(checked(std::move(ior))) {}

Conductor::Conductor(ComplexIor ior, MicrofacetType type, float alpha) : ior_(checked(std::move(ior))) {
  checked_distribution(type, alpha);  // so that a bad alpha names "conductor"
  rough_.emplace(type, alpha, ior_);
}

SampledSpectrum Conductor::eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  return rough_ ? rough_->eval(wo, wi, lambda) : SampledSpectrum(0.0f);
}

float Conductor::pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  return rough_ ? rough_->pdf(wo, wi, lambda) : 0.0f;
}

std::optional<BsdfSample> Conductor::sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                            SampledWavelengths& lambda) const {
  if (rough_) return rough_->sample(wo, u_lobe, u, lambda);
  const float c = abs_cos_theta(wo);
  if (!(c > 0.0f)) return std::nullopt;
  // Law of specular reflection: wi is wo mirrored about the normal (pbrt-v4, section 9.3).
  BsdfSample s;
  s.wi = {-wo.x, -wo.y, wo.z};
  s.delta = true;
  s.pdf = 1.0f;
  // f = F / |cos| per delta, so that the weight is the Fresnel reflectance (pbrt-v4, section 9.4, ConductorBxDF).
  s.f = fresnel_conductor(c, ior_.eta.sample(lambda), ior_.k.sample(lambda)) / c;
  return s;
}

std::string Conductor::describe() const {
  std::string s = rough_ ? "conductor, rough (" + rough_->distribution().describe() + ")" : "conductor, smooth";
  return s + " (eta " + ior_.eta.describe() + ", k " + ior_.k.describe() + ")";
}

}  // namespace candela
