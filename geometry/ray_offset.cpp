#include "geometry/ray_offset.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

#include "geometry/float_rounding.h"

namespace candela {

glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& ng, const glm::vec3& w) {
  // The constants of the published method: below |p| = 1/32 a fixed offset
  // of 1/65536 along the normal, above it 256 ULPs per unit normal component.
  constexpr float kOrigin = 1.0f / 32.0f;
  constexpr float kFloatScale = 1.0f / 65536.0f;
  constexpr float kIntScale = 256.0f;
  const glm::vec3 n = glm::dot(ng, w) < 0.0f ? -ng : ng;
  glm::vec3 out;
  for (int axis = 0; axis < 3; ++axis) {
    const float x = p[axis];
    if (std::abs(x) < kOrigin) {
      out[axis] = x + kFloatScale * n[axis];
      continue;
    }
    // Moving the bit pattern away from zero increases |x|, so for negative x
    // the step is negated to move along +n.
    const auto ulps = static_cast<std::int32_t>(kIntScale * n[axis]);
    const std::int32_t bits = std::bit_cast<std::int32_t>(x);
    out[axis] = std::bit_cast<float>(bits + (x < 0.0f ? -ulps : ulps));
  }
  return out;
}

namespace {
Ray ray_between(const glm::vec3& origin, const glm::vec3& end, const glm::vec3& fallback) {
  const glm::vec3 d = end - origin;
  const float distance = glm::length(d);
  Ray ray;
  ray.origin = origin;
  if (!(distance > 0.0f) || !std::isfinite(distance)) {
    ray.direction = fallback;
    ray.tmax = 0.0f;
    return ray;
  }
  ray.direction = d / distance;
  ray.tmax = distance * (1.0f - kShadowEpsilon);
  return ray;
}
}  // namespace

Ray spawn_ray_to(const SurfaceHit& from, const glm::vec3& target) {
  const glm::vec3 origin = offset_ray_origin(from.position, from.geometric_normal,
                                             from.position_error, target - from.position);
  return ray_between(origin, target, from.geometric_normal);
}

Ray spawn_ray_to(const SurfaceHit& from, const glm::vec3& target, const glm::vec3& target_normal,
                 float target_position_error) {
  const glm::vec3 origin = offset_ray_origin(from.position, from.geometric_normal,
                                             from.position_error, target - from.position);
  const glm::vec3 end =
      offset_ray_origin(target, target_normal, target_position_error, from.position - target);
  return ray_between(origin, end, from.geometric_normal);
}

}  // namespace candela
