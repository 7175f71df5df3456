#include "materials/hemisphere_sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace candela {

glm::vec3 sample_cosine_hemisphere(const glm::vec2& u) {
  const glm::vec2 d = sample_concentric_disk(u);
  const float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}

float cosine_hemisphere_pdf(float cos_theta) { return std::max(0.0f, cos_theta) * std::numbers::inv_pi_v<float>; }

glm::vec3 sample_uniform_hemisphere(const glm::vec2& u) {
  const float z = u.x;
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * std::numbers::pi_v<float> * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

float uniform_hemisphere_pdf() { return 0.5f * std::numbers::inv_pi_v<float>; }

float uniform_sphere_pdf() { return 0.25f * std::numbers::inv_pi_v<float>; }

}  // namespace candela
