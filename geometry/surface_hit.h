#pragma once
// The local geometry where a ray met a surface.

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace candela {

struct SurfaceHit {
  float t = 0.0f;                    // distance along the (unit) ray direction
  glm::vec3 position{0.0f};
  // Unit; the shape's own orientation (Rectangle: edge1 x edge2, Disk: its
  // normal, Sphere: outward, triangle: (v1-v0) x (v2-v0)). Never flipped
  // toward the ray: compare with the ray direction to know the side.
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};
  // Unit; interpolated vertex normals for meshes, else the geometric normal.
  // Always finite (falls back to the geometric normal). Not flipped either.
  glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};
  // Unit, orthogonal to shading_normal: dp/du made orthogonal, or any
  // perpendicular direction where dp/du vanishes (sphere poles).
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};
  glm::vec2 uv{0.0f};
  std::uint32_t shape_index = 0;     // as returned by GeometryScene::add_*
  std::uint32_t primitive_index = 0; // triangle index in the mesh as given; 0 otherwise
  // Conservative bound on |position - exact surface point| (metres), used to
  // push spawned ray origins off the surface (ray_offset.h).
  float position_error = 0.0f;
};

}  // namespace candela
