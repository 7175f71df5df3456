#pragma once
// Points on the shapes, computed in double precision from their parameters
// and rounded once to float, with a conservative bound on the distance from
// the returned float position to the exact surface.
//
// Bounds: rounding to float moves each coordinate by at most u |p_i|
// (u = 2^-24). For the analytic shapes (intersected exactly in double) the
// bound is gamma_5 |p|. Triangles and rectangles are intersected by Embree in
// float arithmetic relative to their vertices, so their bound follows the
// classic barycentric argument (Pharr, Jakob & Humphreys, PBR 3rd ed. 3.9):
// gamma_7 sum_i |b_i| |v_i| over the vertices of the (sub)triangle hit. Both
// are much larger than the rounding actually incurred, which is what makes
// them safe against the ray tracer's own error near the surface.

#include <cstddef>

#include <glm/vec3.hpp>

#include "geometry/disk.h"
#include "geometry/prepared_rectangle.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/triangle_mesh.h"

namespace candela {

struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit, the shape's orientation
  float position_error = 0.0f;         // bound on |position - exact surface point|
};

// corner + u edge1 + v edge2. The prepared form reuses the rectangle's
// precomputed normal and vertex magnitudes (same result).
SurfacePoint rectangle_point(const PreparedRectangle& rectangle, double u, double v);
SurfacePoint rectangle_point(const Rectangle& rectangle, double u, double v);
// (1 - b1 - b2) v0 + b1 v1 + b2 v2 of a mesh triangle; its normal computed,
// or given (PreparedTriangle::geometric_normal).
SurfacePoint triangle_point(const TriangleMesh& mesh, std::size_t triangle, double b1, double b2);
SurfacePoint triangle_point(const TriangleMesh& mesh, std::size_t triangle, double b1, double b2,
                            const glm::vec3& unit_normal);
// center + radius * unit_direction (unit_direction is renormalized).
SurfacePoint sphere_point(const Sphere& sphere, const glm::dvec3& unit_direction);
// The orthogonal projection of p onto the disk's plane.
SurfacePoint disk_point(const Disk& disk, const glm::dvec3& p);

}  // namespace candela
