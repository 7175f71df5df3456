#pragma once
// A ray: origin, unit direction and the parametric interval [tmin, tmax]
// (metres along the direction, since the direction has unit length).

#include <limits>

#include <glm/vec3.hpp>

namespace candela {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  // unit length
  float tmin = 0.0f;
  float tmax = std::numeric_limits<float>::infinity();

  glm::vec3 at(float t) const { return origin + t * direction; }
};

}  // namespace candela
