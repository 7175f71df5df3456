#pragma once
// A flat disk facing along its normal (the normal need not be unit length).
// Its (u, v) parametrization is planar: u, v in [0, 1] across the bounding
// square, along the tangent and bitangent of Frame::from_normal(unit_normal()).

#include <glm/vec3.hpp>

namespace candela {

struct Disk {
  glm::vec3 center{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  float radius = 1.0f;

  // The normal normalized in double precision (all disk code uses this one).
  glm::dvec3 unit_normal() const;
  // pi r^2, m^2.
  double area() const;
  // Throws std::invalid_argument unless center and normal are finite, the
  // normal is non-zero and the radius is positive and finite.
  void validate() const;
};

}  // namespace candela
