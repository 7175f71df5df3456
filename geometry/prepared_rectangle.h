#pragma once
// A rectangle together with everything its hits and its light samples need
// that depends on the rectangle alone: the normal, the area, the hit tangent
// and the magnitudes of the quad's vertices (for the position error bound).
// Computed once, in double precision exactly as Rectangle's own members and
// the per-point code compute them, when the shape enters a GeometryScene, so
// the per-hit and per-sample code (surface_point.h, shape_intersection.h,
// shape_sampling.h) returns the same bits as it would recomputing them.

#include <glm/vec3.hpp>

#include "geometry/rectangle.h"

namespace candela {

struct PreparedRectangle {
  glm::dvec3 corner{0.0}, edge1{1.0, 0.0, 0.0}, edge2{0.0, 1.0, 0.0};  // the rectangle in double
  // |v_i| of the quad Embree traces, (v0 v1 v2 v3) = (c, c+e1, c+e1+e2, c+e2), in double.
  glm::dvec3 abs_vertex[4] = {};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};   // Rectangle::normal()
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};  // edge1 made orthogonal to normal (Frame::from_normal_tangent)
  double area = 1.0;                    // Rectangle::area(), m^2
  float pdf_area = 1.0f;                // 1 / area rounded to float: the uniform area density
};

// The rectangle must be valid (Rectangle::validate).
PreparedRectangle prepare_rectangle(const Rectangle& rectangle);

}  // namespace candela
