#include "geometry/disk.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace candela {

glm::dvec3 Disk::unit_normal() const { return glm::normalize(glm::dvec3(normal)); }

double Disk::area() const {
  const double r = radius;
  return std::numbers::pi * r * r;
}

void Disk::validate() const {
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z)) {
    throw std::invalid_argument("Disk: center must be finite");
  }
  if (!std::isfinite(normal.x) || !std::isfinite(normal.y) || !std::isfinite(normal.z)) {
    throw std::invalid_argument("Disk: normal must be finite");
  }
  if (!(glm::length(glm::dvec3(normal)) > 1e-30)) {
    throw std::invalid_argument("Disk: normal is zero");
  }
  if (!(radius > 0.0f) || !std::isfinite(radius)) {
    std::ostringstream msg;
    msg << "Disk: radius must be positive and finite (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace candela
