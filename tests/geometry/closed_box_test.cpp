// A closed box of six rectangles sharing bit-identical corners is watertight:
// rays from inside never escape, also when aimed exactly at edges and corners.

#include <array>
#include <limits>
#include <ostream>

#include <gtest/gtest.h>

#include "geometry/geometry_scene.h"
#include "geometry/ray_offset.h"
#include "test_support.h"

namespace candela {
namespace {

// Six faces of [lo, hi] with outward normals; every corner vertex computed
// as corner + edge is exact for the values used below.
void add_box(GeometryScene& scene, glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 s = hi - lo;
  const glm::vec3 ex(s.x, 0, 0), ey(0, s.y, 0), ez(0, 0, s.z);
  scene.add_rectangle({lo, ey, ex});                          // z = lo, normal -z
  scene.add_rectangle({{lo.x, lo.y, hi.z}, ex, ey});          // z = hi, +z
  scene.add_rectangle({lo, ex, ez});                          // y = lo, -y
  scene.add_rectangle({{lo.x, hi.y, lo.z}, ez, ex});          // y = hi, +y
  scene.add_rectangle({lo, ez, ey});                          // x = lo, -x
  scene.add_rectangle({{hi.x, lo.y, lo.z}, ey, ez});          // x = hi, +x
}

bool inside(const glm::vec3& p, glm::vec3 lo, glm::vec3 hi, float tol) {
  return p.x >= lo.x - tol && p.y >= lo.y - tol && p.z >= lo.z - tol && p.x <= hi.x + tol &&
         p.y <= hi.y + tol && p.z <= hi.z + tol;
}

struct BoxCase {
  glm::vec3 lo, hi;
};
void PrintTo(const BoxCase& c, std::ostream* os) {
  *os << "box (" << c.lo.x << ", " << c.lo.y << ", " << c.lo.z << ") - (" << c.hi.x << ", " << c.hi.y
      << ", " << c.hi.z << ")";
}

class geometry_ClosedBox : public ::testing::TestWithParam<BoxCase> {};

TEST_P(geometry_ClosedBox, OutwardNormalsAndNoLeaks) {
  const auto [lo, hi] = GetParam();
  GeometryScene scene;
  add_box(scene, lo, hi);
  scene.commit();
  const glm::vec3 center = 0.5f * (lo + hi);
  // A few ULPs of the largest coordinate.
  const float max_coord = glm::max(glm::max(glm::abs(lo.x), glm::abs(lo.y)), glm::max(glm::abs(lo.z),
                          glm::max(glm::abs(hi.x), glm::max(glm::abs(hi.y), glm::abs(hi.z)))));
  const float tol = 8.0f * std::numeric_limits<float>::epsilon() * max_coord + 1e-6f;
  // The faces' normals point outward.
  for (std::uint32_t f = 0; f < 6; ++f) {
    const AreaSample s = scene.sample_shape_area(f, {0.5f, 0.5f});
    EXPECT_GT(glm::dot(s.normal, s.position - center), 0.0f) << f;
  }

  const std::array<glm::vec3, 8> corners = {
      glm::vec3(lo.x, lo.y, lo.z), glm::vec3(hi.x, lo.y, lo.z), glm::vec3(lo.x, hi.y, lo.z),
      glm::vec3(hi.x, hi.y, lo.z), glm::vec3(lo.x, lo.y, hi.z), glm::vec3(hi.x, lo.y, hi.z),
      glm::vec3(lo.x, hi.y, hi.z), glm::vec3(hi.x, hi.y, hi.z)};
  const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                            {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  testing::Rng rng(42);
  int escaped = 0, outside = 0, rays = 0;
  const auto random_inside = [&] {
    // Strictly inside (an origin on a face may legitimately leave the box).
    const glm::vec3 m = 0.01f * (hi - lo);
    return glm::vec3(rng.uniform(lo.x + m.x, hi.x - m.x), rng.uniform(lo.y + m.y, hi.y - m.y),
                     rng.uniform(lo.z + m.z, hi.z - m.z));
  };
  const auto trace = [&](const Ray& r) {
    ++rays;
    const auto h = scene.intersect(r);
    if (!h) {
      ++escaped;
      return std::optional<SurfaceHit>{};
    }
    if (!inside(h->position, lo, hi, tol)) ++outside;
    return h;
  };
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 o = random_inside();
    // Exactly at a corner, at a point on an edge, or anywhere.
    glm::vec3 target;
    const int kind = i % 3;
    if (kind == 0) {
      target = corners[static_cast<std::size_t>(i / 3 % 8)];
    } else if (kind == 1) {
      const auto& e = edges[i / 3 % 12];
      target = glm::mix(corners[static_cast<std::size_t>(e[0])], corners[static_cast<std::size_t>(e[1])],
                        rng.uniform());
    } else {
      target = o + rng.direction();
    }
    std::optional<SurfaceHit> h = trace(Ray{o, glm::normalize(target - o)});
    // Then a random walk of diffuse-like bounces inside, spawned robustly.
    for (int bounce = 0; bounce < 4 && h; ++bounce) {
      const glm::vec3 inward = -h->geometric_normal;  // normals point outward
      h = trace(spawn_ray(*h, rng.hemisphere(inward)));
    }
  }
  EXPECT_GT(rays, 90000);
  EXPECT_EQ(escaped, 0);
  EXPECT_EQ(outside, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Boxes, geometry_ClosedBox,
    ::testing::Values(BoxCase{{-1.25f, -0.5f, -2.0f}, {0.75f, 1.5f, 1.0f}},
                      // 1e5 m from the origin (values exact in float at that scale).
                      BoxCase{{100000.25f, -70000.5f, 30000.0f}, {100002.75f, -69999.0f, 30003.5f}}),
    [](const auto& param_info) { return param_info.index == 0 ? std::string("near_origin") : std::string("far"); });

TEST(geometry_ClosedMesh, RotatedCubeMeshHasNoLeaks) {
  // Rectangles only share bit-identical vertices when axis-aligned; an
  // arbitrarily oriented closed body is a mesh with shared vertices.
  const glm::vec3 offset(3.0f, -1.0f, 2.0f);
  const glm::vec3 a = glm::normalize(glm::vec3(0.8f, 0.3f, -0.2f));
  const glm::vec3 b = glm::normalize(glm::cross(glm::vec3(0.1f, 0.2f, 1.0f), a));
  const glm::vec3 c = glm::cross(a, b);
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.positions.push_back(offset + ((k & 1) ? 1.3f : -1.3f) * a + ((k & 2) ? 0.9f : -0.9f) * b +
                             ((k & 4) ? 1.7f : -1.7f) * c);
  }
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) mesh.indices.insert(mesh.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  GeometryScene scene;
  scene.add_mesh(mesh);
  scene.commit();
  testing::Rng rng(77);
  int escaped = 0, rays = 0;
  for (int i = 0; i < 30000; ++i) {
    const glm::vec3 o = offset + rng.uniform(-1.2f, 1.2f) * a + rng.uniform(-0.8f, 0.8f) * b +
                        rng.uniform(-1.6f, 1.6f) * c;
    glm::vec3 target;
    if (i % 3 == 0) {
      target = mesh.positions[static_cast<std::size_t>(i / 3 % 8)];  // a vertex
    } else if (i % 3 == 1) {
      // A point on an edge of a face, including the diagonals.
      const std::size_t t = static_cast<std::size_t>(i / 3 % 12);
      const glm::vec3& p0 = mesh.positions[mesh.indices[3 * t]];
      const glm::vec3& p1 = mesh.positions[mesh.indices[3 * t + 1 + static_cast<std::size_t>(i / 36 % 2)]];
      target = glm::mix(p0, p1, rng.uniform());
    } else {
      target = o + rng.direction();
    }
    std::optional<SurfaceHit> h = scene.intersect(Ray{o, glm::normalize(target - o)});
    ++rays;
    if (!h) ++escaped;
    // Bounces only from generic hits: a hit exactly on a vertex or an edge of
    // a tilted body lies on the neighbouring faces only up to rounding, and
    // no offset along one face's normal can put the origin inside them all.
    if (i % 3 != 2) continue;
    for (int bounce = 0; bounce < 4 && h; ++bounce) {
      h = scene.intersect(spawn_ray(*h, rng.hemisphere(-h->geometric_normal)));
      ++rays;
      if (!h) ++escaped;
    }
  }
  EXPECT_EQ(rays, 70000);  // 30000 primary rays, 4 bounces after each of 10000
  EXPECT_EQ(escaped, 0);
}

}  // namespace
}  // namespace candela
