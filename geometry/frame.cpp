#include "geometry/frame.h"

namespace candela {

namespace {
// Below this squared length a direction is treated as zero: normalizing it
// would amplify rounding noise into an arbitrary direction.
constexpr float kMinSquaredLength = 1e-30f;

bool all_finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

bool is_usable_direction(const glm::vec3& v) {
  if (!all_finite(v)) return false;
  const float len2 = glm::dot(v, v);
  return std::isfinite(len2) && len2 > kMinSquaredLength;
}

glm::vec3 usable_shading_normal(const glm::vec3& shading, const glm::vec3& geometric) {
  if (is_usable_direction(shading)) return glm::normalize(shading);
  if (is_usable_direction(geometric)) return glm::normalize(geometric);
  return {0.0f, 0.0f, 1.0f};
}

Frame Frame::from_normal(const glm::vec3& unit_normal) {
  Frame f;
  f.normal = unit_normal;
  orthonormal_basis(unit_normal, f.tangent, f.bitangent);
  return f;
}

Frame Frame::from_normal_tangent(const glm::vec3& unit_normal, const glm::vec3& tangent) {
  if (all_finite(tangent)) {
    const glm::vec3 t = tangent - unit_normal * glm::dot(unit_normal, tangent);
    // Relative test: t must keep a meaningful part of the original length.
    const float t2 = glm::dot(t, t);
    const float original2 = glm::dot(tangent, tangent);
    if (std::isfinite(original2) && t2 > kMinSquaredLength && t2 > 1e-10f * original2) {
      Frame f;
      f.normal = unit_normal;
      f.tangent = glm::normalize(t);
      f.bitangent = glm::cross(unit_normal, f.tangent);
      return f;
    }
  }
  return from_normal(unit_normal);
}

Frame Frame::from_shading(const glm::vec3& shading_normal, const glm::vec3& geometric_normal,
                          const glm::vec3& tangent) {
  return from_normal_tangent(usable_shading_normal(shading_normal, geometric_normal), tangent);
}

}  // namespace candela
