#include "geometry/sphere.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace candela {

double Sphere::area() const {
  const double r = radius;
  return 4.0 * std::numbers::pi * r * r;
}

void Sphere::validate() const {
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z)) {
    throw std::invalid_argument("Sphere: center must be finite");
  }
  if (!(radius > 0.0f) || !std::isfinite(radius)) {
    std::ostringstream msg;
    msg << "Sphere: radius must be positive and finite (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace candela
