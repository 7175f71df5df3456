#pragma once
// Any of the shapes a GeometryScene holds.

#include <string_view>
#include <variant>

#include "geometry/disk.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/triangle_mesh.h"

namespace candela {

using Shape = std::variant<Rectangle, Disk, Sphere, TriangleMesh>;

double shape_area(const Shape& shape);
void validate_shape(const Shape& shape);
// "rectangle", "disk", "sphere" or "triangle mesh".
std::string_view shape_kind(const Shape& shape);

}  // namespace candela
