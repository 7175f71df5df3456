#pragma once
// The geometry every point-like light shares in next-event estimation: the
// direction and distance from the receiving point to the light's position, as
// a delta sample (pdf 1, no MIS). The light then fills in the radiance
// equivalent I(-wi) / d^2 of its intensity (inverse-square law).

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "lights/light.h"

namespace candela {

// nullopt when the point coincides with the light.
inline std::optional<LightLiSample> punctual_sample(const glm::vec3& light_position, const glm::vec3& p) {
  const glm::vec3 d = light_position - p;
  const float d2 = glm::dot(d, d);
  if (!(d2 > 0.0f)) return std::nullopt;
  LightLiSample s;
  s.distance = std::sqrt(d2);
  s.wi = d / s.distance;
  s.p_light = light_position;
  s.pdf = 1.0f;
  s.delta = true;
  return s;
}

}  // namespace candela
