#include "geometry/rectangle.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace candela {

namespace {
glm::dvec3 double_cross(const Rectangle& r) {
  return glm::cross(glm::dvec3(r.edge1), glm::dvec3(r.edge2));
}
bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}  // namespace

glm::vec3 Rectangle::normal() const { return glm::vec3(glm::normalize(double_cross(*this))); }

double Rectangle::area() const { return glm::length(double_cross(*this)); }

void Rectangle::validate() const {
  if (!finite(corner) || !finite(edge1) || !finite(edge2)) {
    throw std::invalid_argument("Rectangle: corner and edges must be finite");
  }
  const double a = area();
  // Relative test: the edges must not be (numerically) parallel or zero.
  const double scale = glm::length(glm::dvec3(edge1)) * glm::length(glm::dvec3(edge2));
  if (!(a > 0.0) || !(a > 1e-10 * scale)) {
    std::ostringstream msg;
    msg << "Rectangle: zero area (edges (" << edge1.x << ", " << edge1.y << ", " << edge1.z
        << ") and (" << edge2.x << ", " << edge2.y << ", " << edge2.z
        << ") are zero or parallel)";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace candela
