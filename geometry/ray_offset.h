#pragma once
// Robust origins for rays leaving a surface, so that they do not hit the
// surface they start on again ("self-intersection", shadow acne).
//
// Two published methods:
//  * Waechter & Binder, "A Fast and Robust Method for Avoiding
//    Self-Intersection", Ray Tracing Gems ch. 6 (2019): move the point along
//    the geometric normal by a fixed number of ULPs in integer space (a fixed
//    tiny distance near the origin, where ULPs vanish). Needs no error bound;
//    the offset is about 3e-5 |p| (about 2-3 m at 1e5 m), so it may step over
//    thin or small objects far from the origin.
//  * Error-bound offsetting (Pharr, Jakob & Humphreys, PBR 3rd ed. 3.9.5):
//    move by the hit's conservative position error along the normal, then
//    one ULP further away on every axis (again in integer ULP space). Much
//    tighter; spawn_ray and spawn_ray_to use it with SurfaceHit::position_error.

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "geometry/float_rounding.h"
#include "geometry/ray.h"
#include "geometry/surface_hit.h"

namespace candela {

// Waechter & Binder: p moved off the surface with geometric normal ng, to the
// side of w (w.ng > 0 keeps ng, otherwise -ng). ng must be unit length.
glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& ng, const glm::vec3& w);

// Error-bound offset: p, known to be within position_error of the surface with
// unit normal ng, moved to the side of w so that the whole error ball lies
// behind it, rounded away from the surface. Inline, as spawn_ray: a path calls them at every vertex, and a
// result returned through memory is read back (16 bytes over float stores) before the stores retire.
inline glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& ng, float position_error,
                                   const glm::vec3& w) {
  const glm::vec3 n = glm::dot(ng, w) < 0.0f ? -ng : ng;
  glm::vec3 out = p + position_error * n;
  // Round away: the sum above may have rounded back toward the surface.
  for (int axis = 0; axis < 3; ++axis) {
    if (n[axis] > 0.0f) {
      out[axis] = next_float_up(out[axis]);
    } else if (n[axis] < 0.0f) {
      out[axis] = next_float_down(out[axis]);
    }
  }
  return out;
}

// Fraction of the distance a shadow ray stops short of its target.
inline constexpr float kShadowEpsilon = 1e-4f;

// A ray leaving the hit in the unit direction (tmin 0, tmax infinite).
inline Ray spawn_ray(const SurfaceHit& from, const glm::vec3& direction) {
  Ray ray;
  ray.origin = offset_ray_origin(from.position, from.geometric_normal, from.position_error, direction);
  ray.direction = direction;
  return ray;
}
// A shadow ray from the hit toward a point not on a surface (a point light):
// unit direction, tmax just short of the target.
Ray spawn_ray_to(const SurfaceHit& from, const glm::vec3& target);
// A shadow ray between two surface points: the target is offset toward the
// origin like the origin is, and tmax ends just short of it, so neither end
// surface can occlude the ray.
Ray spawn_ray_to(const SurfaceHit& from, const glm::vec3& target, const glm::vec3& target_normal,
                 float target_position_error);

}  // namespace candela
