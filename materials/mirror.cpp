#include "materials/mirror.h"

#include "materials/reflectance_check.h"

namespace candela {

Mirror::Mirror(Spectrum reflectance) : reflectance_(std::move(reflectance)) {
  check_reflectance(reflectance_, "mirror reflectance");
}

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

std::string Mirror::describe() const { return "mirror (" + reflectance_.describe() + ")"; }

}  // namespace candela
