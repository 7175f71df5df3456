#pragma once
// A planar rectangle: the points corner + u edge1 + v edge2, u, v in [0, 1].
// Everything here (area, intersection, sampling, pdfs) is exact for any
// parallelogram too, so perpendicular edges are not required.

#include <glm/vec3.hpp>

namespace candela {

struct Rectangle {
  glm::vec3 corner{0.0f};
  glm::vec3 edge1{1.0f, 0.0f, 0.0f};
  glm::vec3 edge2{0.0f, 1.0f, 0.0f};

  // normalize(edge1 x edge2).
  glm::vec3 normal() const;
  // |edge1 x edge2|, m^2.
  double area() const;
  // Throws std::invalid_argument unless every coordinate is finite and the
  // edges span a non-zero area.
  void validate() const;
};

}  // namespace candela
