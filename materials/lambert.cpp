#include "materials/lambert.h"

#include <numbers>
#include <stdexcept>

#include "materials/hemisphere_sampling.h"
#include "materials/reflectance_check.h"

namespace candela {

namespace {
Spectrum checked(Spectrum reflectance) {
  check_reflectance(reflectance, "lambert reflectance");
  return reflectance;
}
}  // namespace

Lambert::Lambert(Spectrum reflectance) : reflectance_(checked(std::move(reflectance))) {}

SampledSpectrum Lambert::eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return SampledSpectrum(0.0f);
  return reflectance_.sample(lambda) * std::numbers::inv_pi_v<float>;
}

float Lambert::pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths&) const {
  if (!same_hemisphere(wo, wi)) return 0.0f;
  return cosine_hemisphere_pdf(abs_cos_theta(wi));
}

std::optional<BsdfSample> Lambert::sample(const glm::vec3& wo, float, const glm::vec2& u,
                                          SampledWavelengths& lambda) const {
  glm::vec3 wi = sample_cosine_hemisphere(u);
  if (wo.z < 0.0f) wi.z = -wi.z;  // the side wo is on
  BsdfSample s;
  s.wi = wi;
  s.pdf = cosine_hemisphere_pdf(abs_cos_theta(wi));
  if (s.pdf <= 0.0f) return std::nullopt;
  s.f = reflectance_.sample(lambda) * std::numbers::inv_pi_v<float>;
  return s;
}

std::string Lambert::describe() const { return "lambert (" + reflectance_.spectrum().describe() + ")"; }

}  // namespace candela
