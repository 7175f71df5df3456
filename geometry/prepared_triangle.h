#pragma once
// What every hit on one mesh triangle shares: its geometric normal and,
// depending on whether the mesh has vertex normals, either the whole flat
// shading frame or the direction its tangent follows. Computed once per
// triangle when the mesh enters a GeometryScene (36 bytes per triangle),
// with the same arithmetic the per-hit code used before (double-precision
// normal, Frame::from_normal_tangent), so hits keep their bits.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/triangle_mesh.h"

namespace candela {

struct PreparedTriangle {
  // normalize((v1 - v0) x (v2 - v0)), in double, rounded to float.
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};
  // Meshes without vertex normals: the shading normal of every hit (the
  // geometric normal, renormalized in float). Unused (zero) otherwise.
  glm::vec3 shading_normal{0.0f};
  // Meshes without vertex normals: the unit tangent of every hit. With vertex
  // normals: dp/du (v1 - v0 without uvs), which each hit makes orthogonal to
  // its interpolated normal.
  glm::vec3 tangent{0.0f};
};

// dp/du of a triangle: from its uvs (the edges from vertex 2 solved for
// dp/du) when the mesh has uvs that are not degenerate there, else v1 - v0
// (so that (u, v) = (b1, b2)).
glm::vec3 triangle_dpdu(const TriangleMesh& mesh, std::size_t triangle);

PreparedTriangle prepare_triangle(const TriangleMesh& mesh, std::size_t triangle);
// One per triangle of the mesh, in order.
std::vector<PreparedTriangle> prepare_triangles(const TriangleMesh& mesh);

}  // namespace candela
