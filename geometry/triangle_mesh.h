#pragma once
// An indexed triangle mesh. Triangle i has vertices indices[3i..3i+2] and the
// geometric normal normalize((v1 - v0) x (v2 - v0)) (counter-clockwise front).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace candela {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<glm::vec3> normals;      // optional: empty or one per position (a zero
                                       // normal is allowed: shading falls back to the geometric one)
  std::vector<glm::vec2> uvs;          // optional: empty or one per position

  std::size_t triangle_count() const { return indices.size() / 3; }
  // Area of triangle i (double precision), m^2.
  double triangle_area(std::size_t i) const;
  // (v1 - v0) x (v2 - v0) of triangle i, in double precision (twice the area).
  glm::dvec3 triangle_cross(std::size_t i) const;
  // Sum of the triangle areas, m^2.
  double area() const;
  // Throws std::invalid_argument with the offending index when: the index
  // count is not a multiple of 3, an index is out of range, a position (or
  // normal, or uv) is NaN/infinite, or normals/uvs have the wrong count.
  // Degenerate triangles are not an error here (see drop_degenerate_triangles).
  void validate() const;
};

// True when the triangle has zero area: two indices equal, or its edges are
// zero or parallel (sine of the angle between them below 1e-10).
bool is_degenerate_triangle(const TriangleMesh& mesh, std::size_t triangle);

// A mesh with its degenerate triangles removed (vertices untouched).
struct CleanedMesh {
  TriangleMesh mesh;
  // source_triangle[i]: index in the input mesh of output triangle i.
  std::vector<std::uint32_t> source_triangle;
  // One message per dropped triangle (the library never prints).
  std::vector<std::string> warnings;
};
CleanedMesh drop_degenerate_triangles(TriangleMesh mesh);

}  // namespace candela
