#include "geometry/prepared_rectangle.h"

#include <glm/common.hpp>

#include "geometry/frame.h"

namespace candela {

PreparedRectangle prepare_rectangle(const Rectangle& r) {
  PreparedRectangle p;
  p.corner = glm::dvec3(r.corner);
  p.edge1 = glm::dvec3(r.edge1);
  p.edge2 = glm::dvec3(r.edge2);
  p.abs_vertex[0] = glm::abs(p.corner);
  p.abs_vertex[1] = glm::abs(p.corner + p.edge1);
  p.abs_vertex[2] = glm::abs(p.corner + p.edge1 + p.edge2);
  p.abs_vertex[3] = glm::abs(p.corner + p.edge2);
  p.normal = r.normal();
  p.tangent = Frame::from_normal_tangent(p.normal, r.edge1).tangent;
  p.area = r.area();
  p.pdf_area = static_cast<float>(1.0 / p.area);
  return p;
}

}  // namespace candela
