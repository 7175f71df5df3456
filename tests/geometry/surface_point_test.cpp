// Points on triangles and rectangles stay within their position_error of the exact plane and inside the bounding
// box of the triangle they lie on (for a rectangle, of its exact vertices, up to the final rounding to float),
// also far from the origin and on edges: a point past an edge of a box's face would lie outside the
// neighbouring face.

#include "geometry/surface_point.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "support/test_random.h"

namespace candela {
namespace {

// Distance of p from the plane through a, b, c, in double.
double plane_distance(const glm::vec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  return std::abs(glm::dot(glm::dvec3(p) - a, n));
}

bool in_box(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 lo = glm::min(glm::min(a, b), c), hi = glm::max(glm::max(a, b), c);
  return glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi));
}

// A barycentric pair: anywhere, on an edge (b1 + b2 = 1, or one of them 0) or at a vertex.
glm::vec2 barycentrics(test::TestRandom& rng, int i) {
  const float a = static_cast<float>(rng.uniform()), b = static_cast<float>(rng.uniform());
  switch (i % 5) {
    case 0: return {0.0f, b};
    case 1: return {a, 0.0f};
    case 2: return {a, 1.0f - a};
    case 3: return {i % 2 ? 1.0f : 0.0f, 0.0f};
    default: return a + b <= 1.0f ? glm::vec2(a, b) : glm::vec2(1.0f - a, 1.0f - b);
  }
}

}  // namespace
}  // namespace candela

namespace glm {
// Readable test names for the offsets.
inline void PrintTo(const vec3& v, std::ostream* os) { *os << "(" << v.x << ", " << v.y << ", " << v.z << ")"; }
}  // namespace glm

namespace candela {
namespace {

class geometry_SurfacePoint : public ::testing::TestWithParam<glm::vec3> {};

TEST_P(geometry_SurfacePoint, TrianglePointsAreWithinTheirBoundOfThePlaneAndInsideTheBox) {
  const glm::vec3 o = GetParam();
  TriangleMesh mesh;
  mesh.positions = {o + glm::vec3(0.31f, -0.2f, 0.7f), o + glm::vec3(1.7f, 0.45f, -0.3f),
                    o + glm::vec3(-0.6f, 1.3f, 0.25f)};
  mesh.indices = {0, 1, 2};
  const auto& v = mesh.positions;
  test::TestRandom rng(11);
  int far = 0, outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec2 b = barycentrics(rng, i);
    const SurfacePoint p = triangle_point(mesh, 0, b.x, b.y);
    far += plane_distance(p.position, v[0], v[1], v[2]) > p.position_error;
    outside += !in_box(p.position, v[0], v[1], v[2]);
  }
  EXPECT_EQ(far, 0);
  EXPECT_EQ(outside, 0);
}

TEST_P(geometry_SurfacePoint, RectanglePointsAreWithinTheirBoundOfThePlaneAndInsideTheirTriangleBox) {
  const glm::vec3 o = GetParam();
  const Rectangle r{o + glm::vec3(0.3f, -1.7f, 2.1f), {0.4f, 0.1f, -0.2f}, {-0.05f, 0.3f, 0.25f}};
  const PreparedRectangle prepared = prepare_rectangle(r);
  const glm::dvec3 c(r.corner), e1(r.edge1), e2(r.edge2);
  const glm::dvec3 q[4] = {c, c + e1, c + e1 + e2, c + e2};  // exact
  // The box of three exact vertices, widened to the floats just outside it.
  const auto in_rounded_box = [](const glm::vec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& d) {
    for (int i = 0; i < 3; ++i) {
      const double lo = std::min({a[i], b[i], d[i]}), hi = std::max({a[i], b[i], d[i]});
      const float flo = std::nextafter(static_cast<float>(lo), -INFINITY);
      const float fhi = std::nextafter(static_cast<float>(hi), INFINITY);
      if (p[i] < flo || p[i] > fhi) return false;
    }
    return true;
  };
  test::TestRandom rng(12);
  int far = 0, outside = 0;
  for (int i = 0; i < 20000; ++i) {
    // (u, v) over the whole square, with its edges and its diagonal.
    glm::vec2 uv = barycentrics(rng, i);
    if (i % 7 < 3) uv = glm::vec2(1.0f) - uv;
    const SurfacePoint p = rectangle_point(prepared, uv.x, uv.y);
    const bool first = uv.x + uv.y <= 1.0f;  // Embree's split: (v0, v1, v3) and (v2, v3, v1)
    const glm::dvec3 &a = first ? q[0] : q[2], &b = q[1], &d = q[3];
    far += plane_distance(p.position, a, b, d) > p.position_error;
    outside += !in_rounded_box(p.position, a, b, d);
  }
  EXPECT_EQ(far, 0);
  EXPECT_EQ(outside, 0);
}

INSTANTIATE_TEST_SUITE_P(Offsets, geometry_SurfacePoint,
                         ::testing::Values(glm::vec3(0.0f), glm::vec3(100000.25f, -70000.5f, 30000.0f),
                                           glm::vec3(-3.0e6f, 2.5e5f, 1.0e7f)));

}  // namespace
}  // namespace candela
