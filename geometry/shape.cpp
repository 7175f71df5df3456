#include "geometry/shape.h"

namespace candela {

double shape_area(const Shape& shape) {
  return std::visit([](const auto& s) { return s.area(); }, shape);
}

void validate_shape(const Shape& shape) {
  std::visit([](const auto& s) { s.validate(); }, shape);
}

std::string_view shape_kind(const Shape& shape) {
  struct Kind {
    std::string_view operator()(const Rectangle&) const { return "rectangle"; }
    std::string_view operator()(const Disk&) const { return "disk"; }
    std::string_view operator()(const Sphere&) const { return "sphere"; }
    std::string_view operator()(const TriangleMesh&) const { return "triangle mesh"; }
  };
  return std::visit(Kind{}, shape);
}

}  // namespace candela
