#include "geometry/surface_point.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "geometry/float_rounding.h"

namespace candela {

namespace {
// Bound for a float point whose exact counterpart is within double rounding
// of the surface: gamma_5 |p| (Euclidean length of the per-axis bounds
// gamma_5 |p_i|, which is the length of p itself).
float analytic_error(const glm::vec3& p) {
  return gamma_bound(5) * glm::length(p);
}

// |v| per component with std::fabs (a mask, where glm::abs compares and
// branches per component); the same values, up to the sign of a zero.
glm::vec3 fabs3(const glm::vec3& v) { return {std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}; }

// gamma_7 |sum_i |w_i| |v_i|| for a point interpolated from float vertices.
float interpolated_error(const glm::vec3& weighted_abs_sum) {
  return gamma_bound(7) * glm::length(weighted_abs_sum);
}

// A float barycentric combination can round past the triangle's bounding box (b0 x0 + b1 x1 with x0 = x1
// need not give x0), which the exact point never leaves: a point on a box's edge would then lie just outside
// the neighbouring face, and a ray spawned there could leak out. Clamping to the box moves the point toward
// the exact one on every axis, so the bound still holds.
glm::vec3 within_bounds(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return glm::clamp(p, glm::min(glm::min(a, b), c), glm::max(glm::max(a, b), c));
}
}  // namespace

SurfacePoint rectangle_point(const PreparedRectangle& r, float u, float v) {
  // Embree splits the quad (v0 v1 v2 v3) = (c, c+e1, c+e1+e2, c+e2) into the triangles (v0, v1, v3) and
  // (v2, v3, v1); the point is interpolated over the float vertices of the one hit, as the bound assumes.
  const glm::vec3* q = r.vertex;
  const glm::vec3* a = r.abs_vertex;
  glm::vec3 p, weighted;
  if (u + v <= 1.0f) {
    const float b0 = 1.0f - u - v;
    p = within_bounds(b0 * q[0] + u * q[1] + v * q[3], q[0], q[1], q[3]);
    weighted = std::abs(b0) * a[0] + std::abs(u) * a[1] + std::abs(v) * a[3];
  } else {
    const float b2 = u + v - 1.0f, b3 = 1.0f - u, b1 = 1.0f - v;
    p = within_bounds(b2 * q[2] + b3 * q[3] + b1 * q[1], q[2], q[3], q[1]);
    weighted = std::abs(b2) * a[2] + std::abs(b3) * a[3] + std::abs(b1) * a[1];
  }
  SurfacePoint out;
  out.position = p;
  out.normal = r.normal;
  out.position_error = interpolated_error(weighted);
  return out;
}

SurfacePoint rectangle_point(const Rectangle& r, float u, float v) {
  return rectangle_point(prepare_rectangle(r), u, v);
}

SurfacePoint triangle_point(const TriangleMesh& mesh, std::size_t triangle, float b1, float b2,
                            const glm::vec3& unit_normal) {
  const glm::vec3& p0 = mesh.positions[mesh.indices[3 * triangle]];
  const glm::vec3& p1 = mesh.positions[mesh.indices[3 * triangle + 1]];
  const glm::vec3& p2 = mesh.positions[mesh.indices[3 * triangle + 2]];
  const float b0 = 1.0f - b1 - b2;
  SurfacePoint out;
  out.position = within_bounds(b0 * p0 + b1 * p1 + b2 * p2, p0, p1, p2);
  out.normal = unit_normal;
  out.position_error =
      interpolated_error(std::abs(b0) * fabs3(p0) + std::abs(b1) * fabs3(p1) + std::abs(b2) * fabs3(p2));
  return out;
}

SurfacePoint triangle_point(const TriangleMesh& mesh, std::size_t triangle, float b1, float b2) {
  return triangle_point(mesh, triangle, b1, b2, glm::vec3(glm::normalize(mesh.triangle_cross(triangle))));
}

SurfacePoint sphere_point(const Sphere& sphere, const glm::dvec3& unit_direction) {
  const glm::dvec3 n = glm::normalize(unit_direction);
  const glm::dvec3 p = glm::dvec3(sphere.center) + static_cast<double>(sphere.radius) * n;
  SurfacePoint out;
  out.position = glm::vec3(p);
  out.normal = glm::vec3(n);
  out.position_error = analytic_error(out.position);
  return out;
}

SurfacePoint disk_point(const Disk& disk, const glm::dvec3& p) {
  const glm::dvec3 n = disk.unit_normal();
  const glm::dvec3 c(disk.center);
  const glm::dvec3 on_plane = p - glm::dot(p - c, n) * n;
  SurfacePoint out;
  out.position = glm::vec3(on_plane);
  out.normal = glm::vec3(n);
  out.position_error = analytic_error(out.position);
  return out;
}

}  // namespace candela
