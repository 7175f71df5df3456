#pragma once
// A sphere with outward normals. (u, v) = (phi / 2pi, theta / pi) in spherical
// coordinates about the world +z axis through its center.

#include <glm/vec3.hpp>

namespace candela {

struct Sphere {
  glm::vec3 center{0.0f};
  float radius = 1.0f;

  // 4 pi r^2, m^2.
  double area() const;
  // Throws std::invalid_argument unless the center is finite and the radius
  // is positive and finite.
  void validate() const;
};

}  // namespace candela
