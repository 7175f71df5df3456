#include "geometry/prepared_triangle.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "geometry/frame.h"

namespace candela {

glm::vec3 triangle_dpdu(const TriangleMesh& mesh, std::size_t triangle) {
  const std::uint32_t i0 = mesh.indices[3 * triangle];
  const std::uint32_t i1 = mesh.indices[3 * triangle + 1];
  const std::uint32_t i2 = mesh.indices[3 * triangle + 2];
  const glm::vec3& p0 = mesh.positions[i0];
  const glm::vec3& p1 = mesh.positions[i1];
  const glm::vec3& p2 = mesh.positions[i2];
  if (!mesh.uvs.empty()) {
    // Solve dp = dpdu du + dpdv dv over the edges from vertex 2.
    const glm::dvec2 duv02 = glm::dvec2(mesh.uvs[i0]) - glm::dvec2(mesh.uvs[i2]);
    const glm::dvec2 duv12 = glm::dvec2(mesh.uvs[i1]) - glm::dvec2(mesh.uvs[i2]);
    const glm::dvec3 dp02 = glm::dvec3(p0) - glm::dvec3(p2);
    const glm::dvec3 dp12 = glm::dvec3(p1) - glm::dvec3(p2);
    const double det = duv02.x * duv12.y - duv02.y * duv12.x;
    if (std::abs(det) > 1e-20) return glm::vec3((duv12.y * dp02 - duv02.y * dp12) / det);
  }
  return p1 - p0;
}

PreparedTriangle prepare_triangle(const TriangleMesh& mesh, std::size_t triangle) {
  PreparedTriangle t;
  t.geometric_normal = glm::vec3(glm::normalize(mesh.triangle_cross(triangle)));
  const glm::vec3 dpdu = triangle_dpdu(mesh, triangle);
  if (mesh.normals.empty()) {
    t.shading_normal = usable_shading_normal(t.geometric_normal, t.geometric_normal);
    t.tangent = Frame::from_normal_tangent(t.shading_normal, dpdu).tangent;
  } else {
    t.tangent = dpdu;
  }
  return t;
}

std::vector<PreparedTriangle> prepare_triangles(const TriangleMesh& mesh) {
  std::vector<PreparedTriangle> out;
  out.reserve(mesh.triangle_count());
  for (std::size_t i = 0; i < mesh.triangle_count(); ++i) out.push_back(prepare_triangle(mesh, i));
  return out;
}

}  // namespace candela
