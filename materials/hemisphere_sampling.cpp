#include "materials/hemisphere_sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace candela {

glm::vec2 sample_concentric_disk(const glm::vec2& u) {
  const glm::vec2 o = 2.0f * u - glm::vec2(1.0f);
  if (o.x == 0.0f && o.y == 0.0f) return {0.0f, 0.0f};
  constexpr float quarter_pi = std::numbers::pi_v<float> / 4.0f;
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = quarter_pi * (o.y / o.x);
  } else {
    r = o.y;
    theta = 2.0f * quarter_pi - quarter_pi * (o.x / o.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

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

glm::vec3 sample_uniform_sphere(const glm::vec2& u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * std::numbers::pi_v<float> * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

float uniform_sphere_pdf() { return 0.25f * std::numbers::inv_pi_v<float>; }

}  // namespace candela
