#include "geometry/prepared_rectangle.h"

#include <glm/common.hpp>

#include "geometry/frame.h"

namespace candela {

PreparedRectangle prepare_rectangle(const Rectangle& r) {
  PreparedRectangle p;
  p.corner = glm::dvec3(r.corner);
  p.edge1 = glm::dvec3(r.edge1);
  p.edge2 = glm::dvec3(r.edge2);
  const glm::vec3 vertices[4] = {r.corner, r.corner + r.edge1, r.corner + r.edge1 + r.edge2, r.corner + r.edge2};
  for (int i = 0; i < 4; ++i) {
    p.vertex[i] = vertices[i];
    p.abs_vertex[i] = glm::abs(vertices[i]);
  }
  p.normal = r.normal();
  p.tangent = Frame::from_normal_tangent(p.normal, r.edge1).tangent;
  p.area = r.area();
  p.pdf_area = static_cast<float>(1.0 / p.area);
  return p;
}

}  // namespace candela
