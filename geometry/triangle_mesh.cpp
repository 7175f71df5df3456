#include "geometry/triangle_mesh.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace candela {

namespace {
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// Sine of the angle between the edges below which a triangle counts as flat.
constexpr double kDegenerateSine = 1e-10;
}  // namespace

glm::dvec3 TriangleMesh::triangle_cross(std::size_t i) const {
  const glm::dvec3 p0(positions[indices[3 * i]]);
  const glm::dvec3 p1(positions[indices[3 * i + 1]]);
  const glm::dvec3 p2(positions[indices[3 * i + 2]]);
  return glm::cross(p1 - p0, p2 - p0);
}

double TriangleMesh::triangle_area(std::size_t i) const {
  return 0.5 * glm::length(triangle_cross(i));
}

double TriangleMesh::area() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < triangle_count(); ++i) sum += triangle_area(i);
  return sum;
}

void TriangleMesh::validate() const {
  if (indices.size() % 3 != 0) {
    std::ostringstream msg;
    msg << "TriangleMesh: " << indices.size() << " indices is not a multiple of 3";
    throw std::invalid_argument(msg.str());
  }
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!finite(positions[i])) {
      std::ostringstream msg;
      msg << "TriangleMesh: position " << i << " is not finite (" << positions[i].x << ", "
          << positions[i].y << ", " << positions[i].z << ")";
      throw std::invalid_argument(msg.str());
    }
  }
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] >= positions.size()) {
      std::ostringstream msg;
      msg << "TriangleMesh: index " << indices[k] << " of triangle " << k / 3
          << " is out of range (" << positions.size() << " positions)";
      throw std::invalid_argument(msg.str());
    }
  }
  if (!normals.empty()) {
    if (normals.size() != positions.size()) {
      std::ostringstream msg;
      msg << "TriangleMesh: " << normals.size() << " normals for " << positions.size()
          << " positions (must be equal, or no normals)";
      throw std::invalid_argument(msg.str());
    }
    for (std::size_t i = 0; i < normals.size(); ++i) {
      if (!finite(normals[i])) {
        std::ostringstream msg;
        msg << "TriangleMesh: normal " << i << " is not finite";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  if (!uvs.empty()) {
    if (uvs.size() != positions.size()) {
      std::ostringstream msg;
      msg << "TriangleMesh: " << uvs.size() << " uvs for " << positions.size()
          << " positions (must be equal, or no uvs)";
      throw std::invalid_argument(msg.str());
    }
    for (std::size_t i = 0; i < uvs.size(); ++i) {
      if (!finite(uvs[i])) {
        std::ostringstream msg;
        msg << "TriangleMesh: uv " << i << " is not finite";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

bool is_degenerate_triangle(const TriangleMesh& mesh, std::size_t triangle) {
  const std::uint32_t i0 = mesh.indices[3 * triangle];
  const std::uint32_t i1 = mesh.indices[3 * triangle + 1];
  const std::uint32_t i2 = mesh.indices[3 * triangle + 2];
  if (i0 == i1 || i1 == i2 || i0 == i2) return true;
  const glm::dvec3 p0(mesh.positions[i0]);
  const glm::dvec3 e1 = glm::dvec3(mesh.positions[i1]) - p0;
  const glm::dvec3 e2 = glm::dvec3(mesh.positions[i2]) - p0;
  const double cross = glm::length(glm::cross(e1, e2));
  return !(cross > kDegenerateSine * glm::length(e1) * glm::length(e2));
}

CleanedMesh drop_degenerate_triangles(TriangleMesh mesh) {
  CleanedMesh out;
  std::vector<std::uint32_t> kept;
  kept.reserve(mesh.indices.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (is_degenerate_triangle(mesh, t)) {
      std::ostringstream msg;
      msg << "triangle " << t << " (vertices " << mesh.indices[3 * t] << ", "
          << mesh.indices[3 * t + 1] << ", " << mesh.indices[3 * t + 2]
          << ") has zero area and was dropped";
      out.warnings.push_back(msg.str());
      continue;
    }
    kept.insert(kept.end(), mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t),
                mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
    out.source_triangle.push_back(static_cast<std::uint32_t>(t));
  }
  mesh.indices = std::move(kept);
  out.mesh = std::move(mesh);
  return out;
}

}  // namespace candela
