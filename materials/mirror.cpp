#include "materials/mirror.h"

#include "materials/reflectance_check.h"

namespace candela {

namespace {
Spectrum checked(Spectrum reflectance) {
  check_reflectance(reflectance, "mirror reflectance");
  return reflectance;
}
}  // namespace

Mirror::Mirror(Spectrum reflectance) : reflectance_(checked(std::move(reflectance))) {}

std::optional<BsdfSample> Mirror::sample(const glm::vec3& wo, float, const glm::vec2&,
                                         SampledWavelengths& lambda) const {
  BsdfSample s;
  s.wi = {-wo.x, -wo.y, wo.z};
  s.delta = true;
  s.pdf = 1.0f;
  const float c = abs_cos_theta(s.wi);
  if (c <= 0.0f) return std::nullopt;
  s.f = reflectance_.sample(lambda) / c;  // so that weight() = reflectance
  return s;
}

std::string Mirror::describe() const { return "mirror (" + reflectance_.spectrum().describe() + ")"; }

}  // namespace candela
