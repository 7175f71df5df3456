// The quantities prepared once per shape (prepared_rectangle.h,
// prepared_triangle.h) are the ones the per-hit code used to recompute: the
// same normal, area and density bits, and frames that are orthonormal.

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/prepared_rectangle.h"
#include "geometry/prepared_triangle.h"
#include "geometry/shape_intersection.h"
#include "geometry/shape_sampling.h"

namespace candela {
namespace {

TEST(geometry_PreparedShape, RectangleMatchesItsDefinition) {
  // A parallelogram, off the origin, with edges along no axis.
  const Rectangle r{{0.3f, -1.7f, 2.1f}, {0.4f, 0.1f, -0.2f}, {-0.05f, 0.3f, 0.25f}};
  const PreparedRectangle p = prepare_rectangle(r);
  EXPECT_EQ(p.normal, r.normal());
  EXPECT_EQ(p.area, r.area());
  EXPECT_EQ(p.pdf_area, static_cast<float>(1.0 / r.area()));
  EXPECT_EQ(p.tangent, Frame::from_normal_tangent(r.normal(), r.edge1).tangent);
  EXPECT_NEAR(glm::length(p.tangent), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(p.tangent, p.normal), 0.0f, 1e-6f);
  const glm::dvec3 c(r.corner), e1(r.edge1), e2(r.edge2);
  EXPECT_EQ(p.abs_vertex[0], glm::abs(c));
  EXPECT_EQ(p.abs_vertex[1], glm::abs(c + e1));
  EXPECT_EQ(p.abs_vertex[2], glm::abs(c + e1 + e2));
  EXPECT_EQ(p.abs_vertex[3], glm::abs(c + e2));
  // Samples and hits carry the prepared normal and density.
  const AreaSample s = sample_area(p, {0.3f, 0.8f});
  EXPECT_EQ(s.normal, p.normal);
  EXPECT_EQ(s.pdf_area, p.pdf_area);
  const SurfaceHit h = rectangle_hit(p, 1.0f, 0.6f, 0.2f);
  EXPECT_EQ(h.geometric_normal, p.normal);
  EXPECT_EQ(h.tangent, p.tangent);
  EXPECT_EQ(pdf_solid_angle(p, {0, 0, 0}, s.position, s.normal),
            area_to_solid_angle_pdf(p.pdf_area, {0, 0, 0}, s.position, s.normal));
}

TriangleMesh one_triangle() {
  TriangleMesh m;
  m.positions = {{0.2f, -0.1f, 1.3f}, {1.1f, 0.3f, 0.9f}, {0.4f, 0.8f, 1.6f}};
  m.indices = {0, 1, 2};
  return m;
}

TEST(geometry_PreparedShape, FlatTriangleCarriesItsWholeFrame) {
  const TriangleMesh m = one_triangle();
  const PreparedTriangle p = prepare_triangle(m, 0);
  EXPECT_EQ(p.geometric_normal, glm::vec3(glm::normalize(m.triangle_cross(0))));
  EXPECT_EQ(p.shading_normal, usable_shading_normal(p.geometric_normal, p.geometric_normal));
  EXPECT_EQ(p.tangent, Frame::from_normal_tangent(p.shading_normal, m.positions[1] - m.positions[0]).tangent);
  EXPECT_NEAR(glm::length(p.tangent), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(p.tangent, p.shading_normal), 0.0f, 1e-6f);
  const SurfaceHit h = triangle_hit(m, p, 0, 1.0f, 0.25f, 0.5f);
  EXPECT_EQ(h.geometric_normal, p.geometric_normal);
  EXPECT_EQ(h.shading_normal, p.shading_normal);
  EXPECT_EQ(h.tangent, p.tangent);
  EXPECT_EQ(h.uv, glm::vec2(0.25f, 0.5f));
}

TEST(geometry_PreparedShape, SmoothTriangleKeepsDpduForEachHit) {
  TriangleMesh m = one_triangle();
  m.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  m.uvs = {{0, 0}, {2, 0}, {0, 3}};
  const PreparedTriangle p = prepare_triangle(m, 0);
  EXPECT_EQ(p.tangent, triangle_dpdu(m, 0));
  // With these uvs, dp/du = (v1 - v0) / 2.
  const glm::vec3 expected = 0.5f * (m.positions[1] - m.positions[0]);
  EXPECT_NEAR(glm::length(p.tangent - expected), 0.0f, 1e-6f);
  const SurfaceHit h = triangle_hit(m, p, 0, 1.0f, 0.25f, 0.5f);
  EXPECT_NEAR(glm::length(h.shading_normal), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(h.tangent, h.shading_normal), 0.0f, 1e-6f);
  EXPECT_GT(glm::dot(h.tangent, expected), 0.0f);
}

}  // namespace
}  // namespace candela
