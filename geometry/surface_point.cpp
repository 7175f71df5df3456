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
glm::dvec3 fabs3(const glm::dvec3& v) { return {std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}; }

// gamma_7 |sum_i |w_i| |v_i|| for a point interpolated from float vertices.
float interpolated_error(const glm::dvec3& weighted_abs_sum) {
  return gamma_bound(7) * static_cast<float>(glm::length(weighted_abs_sum));
}
}  // namespace

SurfacePoint rectangle_point(const PreparedRectangle& r, double u, double v) {
  const glm::dvec3 p = r.corner + u * r.edge1 + v * r.edge2;
  // Embree splits the quad (v0 v1 v2 v3) = (c, c+e1, c+e1+e2, c+e2) into the
  // triangles (v0, v1, v3) and (v2, v3, v1); weight the vertices of the one hit.
  const glm::dvec3* a = r.abs_vertex;
  glm::dvec3 weighted;
  if (u + v <= 1.0) {
    weighted = std::abs(1.0 - u - v) * a[0] + std::abs(u) * a[1] + std::abs(v) * a[3];
  } else {
    weighted = std::abs(u + v - 1.0) * a[2] + std::abs(1.0 - u) * a[3] + std::abs(1.0 - v) * a[1];
  }
  SurfacePoint out;
  out.position = glm::vec3(p);
  out.normal = r.normal;
  out.position_error = interpolated_error(weighted);
  return out;
}

SurfacePoint rectangle_point(const Rectangle& r, double u, double v) {
  return rectangle_point(prepare_rectangle(r), u, v);
}

SurfacePoint triangle_point(const TriangleMesh& mesh, std::size_t triangle, double b1, double b2,
                            const glm::vec3& unit_normal) {
  const glm::dvec3 p0(mesh.positions[mesh.indices[3 * triangle]]);
  const glm::dvec3 p1(mesh.positions[mesh.indices[3 * triangle + 1]]);
  const glm::dvec3 p2(mesh.positions[mesh.indices[3 * triangle + 2]]);
  const double b0 = 1.0 - b1 - b2;
  const glm::dvec3 p = b0 * p0 + b1 * p1 + b2 * p2;
  const glm::dvec3 weighted =
      std::abs(b0) * fabs3(p0) + std::abs(b1) * fabs3(p1) + std::abs(b2) * fabs3(p2);
  SurfacePoint out;
  out.position = glm::vec3(p);
  out.normal = unit_normal;
  out.position_error = interpolated_error(weighted);
  return out;
}

SurfacePoint triangle_point(const TriangleMesh& mesh, std::size_t triangle, double b1, double b2) {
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
