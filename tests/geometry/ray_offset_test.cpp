// No self-intersection: rays spawned from hits on every shape never hit the
// surface they leave, near the origin and 1e5 m away from it.

#include "geometry/ray_offset.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "geometry/geometry_scene.h"
#include "geometry/shape_intersection.h"
#include "test_support.h"

namespace candela {
namespace {

enum class Method { kErrorBound, kWaechterBinder };

struct Case {
  std::string name;
  std::function<std::uint32_t(GeometryScene&, glm::vec3 offset)> add;
  float size;           // rough extent, m
  bool closed_convex;   // sphere, tetrahedron: inward rays must hit the far side
  glm::vec3 center{0.0f};  // for spheres (inward reference), before offset
  float radius = 0.0f;     // spheres only
};

TriangleMesh tilted_grid(glm::vec3 offset) {
  // A planar 8x8 grid of triangles in a tilted plane, plus one long sliver
  // triangle reaching 100 m away in the same plane.
  const glm::vec3 a = glm::normalize(glm::vec3(1.0f, 0.3f, -0.2f));
  const glm::vec3 b = glm::normalize(glm::cross(glm::vec3(0.2f, 0.1f, 1.0f), a));
  TriangleMesh m;
  const int n = 8;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      m.positions.push_back(offset + 0.5f * static_cast<float>(i) * a + 0.5f * static_cast<float>(j) * b);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto v = static_cast<std::uint32_t>(j * (n + 1) + i);
      m.indices.insert(m.indices.end(), {v, v + 1, v + n + 2, v, v + n + 2, v + n + 1});
    }
  }
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(offset - 1.0f * b);
  m.positions.push_back(offset - 1.0f * b + 100.0f * a);
  m.positions.push_back(offset - 0.5f * b);
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  return m;
}

TriangleMesh tetrahedron(glm::vec3 offset) {
  TriangleMesh m;
  m.positions = {offset + glm::vec3(0.1f, 0.2f, 1.7f), offset + glm::vec3(1.6f, -0.7f, -0.6f),
                 offset + glm::vec3(-1.3f, -1.1f, -0.5f), offset + glm::vec3(-0.2f, 1.5f, -0.4f)};
  // Outward winding: check each face against the centroid and flip if needed.
  const std::uint32_t faces[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  glm::dvec3 centroid(0.0);
  for (const auto& p : m.positions) centroid += glm::dvec3(p) / 4.0;
  for (const auto& f : faces) {
    const glm::dvec3 p0(m.positions[f[0]]), p1(m.positions[f[1]]), p2(m.positions[f[2]]);
    const bool outward = glm::dot(glm::cross(p1 - p0, p2 - p0), p0 - centroid) > 0.0;
    m.indices.insert(m.indices.end(), {f[0], outward ? f[1] : f[2], outward ? f[2] : f[1]});
  }
  return m;
}

std::vector<Case> cases() {
  return {
      {"rectangle",
       [](GeometryScene& s, glm::vec3 o) {
         return s.add_rectangle({o + glm::vec3(-1.3f, -0.7f, 0.2f), {2.9f, 0.4f, -0.8f}, {-0.3f, 2.1f, 0.7f}});
       },
       3.0f, false},
      {"disk",
       [](GeometryScene& s, glm::vec3 o) {
         return s.add_disk({o + glm::vec3(0.3f, -0.2f, 0.1f), {0.3f, -0.5f, 0.8f}, 1.5f});
       },
       3.0f, false},
      {"sphere",
       [](GeometryScene& s, glm::vec3 o) { return s.add_sphere({o + glm::vec3(0.4f, 0.1f, -0.3f), 1.0f}); },
       2.0f, true, glm::vec3(0.4f, 0.1f, -0.3f), 1.0f},
      {"planar mesh", [](GeometryScene& s, glm::vec3 o) { return s.add_mesh(tilted_grid(o)); }, 4.0f, false},
      {"tetrahedron", [](GeometryScene& s, glm::vec3 o) { return s.add_mesh(tetrahedron(o)); }, 3.0f, true},
  };
}

struct Result {
  int hits_in = 0;      // incoming rays that found the surface
  int failures = 0;     // self-intersections
  int left_through_edge = 0;
  std::string first_failure;
};

// Whether p is strictly inside a closed convex mesh with outward winding
// (spheres: always true here, their inward rays never escape).
bool inside_convex_mesh(const GeometryScene& scene, std::uint32_t id, const glm::vec3& p) {
  const auto* mesh = std::get_if<TriangleMesh>(&scene.shape(id));
  if (!mesh) return true;
  for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
    const glm::dvec3 p0(mesh->positions[mesh->indices[3 * t]]);
    if (glm::dot(glm::dvec3(p) - p0, mesh->triangle_cross(t)) >= 0.0) return false;
  }
  return true;
}

// n points on the shape, each reached by a ray from a random side; from each,
// one ray spawned into a random hemisphere (both sides of planar shapes,
// inward and outward for closed ones unless outward_only).
Result run(const Case& c, glm::vec3 offset, Method method, bool outward_only, int n, std::uint32_t seed) {
  GeometryScene scene;
  const std::uint32_t id = c.add(scene, offset);
  scene.commit();
  testing::Rng rng(seed);
  Result result;
  const auto fail = [&](const std::string& what) {
    if (result.failures++ == 0) result.first_failure = what;
  };
  for (int i = 0; i < n; ++i) {
    const AreaSample q = scene.sample_shape_area(id, rng.uniform2());
    // Arrive from the normal side, or (for planar shapes) from either side.
    const float arrive_side = (c.closed_convex || rng.uniform() < 0.5f) ? 1.0f : -1.0f;
    const glm::vec3 from = q.position + 2.0f * c.size * rng.hemisphere(arrive_side * q.normal);
    const auto hit = scene.intersect(Ray{from, glm::normalize(q.position - from)});
    if (!hit || hit->shape_index != id) continue;  // grazing arrivals may miss; rare
    ++result.hits_in;

    const bool outward = outward_only || rng.uniform() < 0.5f;
    const float side = outward ? arrive_side : -arrive_side;
    const glm::vec3 w = rng.hemisphere(side * hit->geometric_normal);
    const Ray out = method == Method::kErrorBound
                        ? spawn_ray(*hit, w)
                        : Ray{offset_ray_origin(hit->position, hit->geometric_normal, w), w};
    const auto again = scene.intersect(out);
    const auto describe = [&](const std::string& what) {
      std::ostringstream msg;
      msg << c.name << " i=" << i << " p=(" << hit->position.x << ", " << hit->position.y << ", "
          << hit->position.z << ") err=" << hit->position_error << " " << what;
      return msg.str();
    };
    if (!c.closed_convex || outward) {
      // A ray leaving a plane, or a convex body outward, can never meet it
      // again. (The grid's vertices rounded to float are not exactly
      // coplanar, so for it only the triangle left counts.)
      const bool is_mesh = std::holds_alternative<TriangleMesh>(scene.shape(id));
      if (again && again->shape_index == id &&
          (c.closed_convex || !is_mesh || again->primitive_index == hit->primitive_index)) {
        fail(describe("re-hit at t=" + std::to_string(again->t)));
      }
      continue;
    }
    // Inward into a closed convex shape: must hit the far side, not the start.
    if (!again) {
      // Legitimate only where the offset origin left the body: within
      // position_error of an edge whose dihedral angle is acute.
      if (!inside_convex_mesh(scene, id, out.origin)) {
        ++result.left_through_edge;
        continue;
      }
      fail(describe("inward ray escaped"));
      continue;
    }
    if (c.radius > 0.0f) {
      const Sphere sphere{offset + c.center, c.radius};
      const auto t_exact = intersect_sphere(sphere, glm::dvec3(out.origin), glm::dvec3(out.direction),
                                            0.0, 1e30);
      if (!t_exact || std::abs(again->t - *t_exact) > 1e-4 * c.radius + 1e-6 * *t_exact) {
        fail(describe("inward t=" + std::to_string(again->t) + " expected " +
                      std::to_string(t_exact ? *t_exact : -1.0)));
      }
    } else if (again->primitive_index == hit->primitive_index) {
      fail(describe("inward re-hit own triangle at t=" + std::to_string(again->t)));
    }
  }
  return result;
}

constexpr int kPoints = 100000;
const glm::vec3 kFar(1.0e5f, -7.0e4f, 3.0e4f);

TEST(geometry_RayOffset, SpawnRayNeverSelfIntersectsNearOrigin) {
  std::uint32_t seed = 100;
  for (const Case& c : cases()) {
    const Result r = run(c, glm::vec3(0.0f), Method::kErrorBound, false, kPoints, ++seed);
    EXPECT_GT(r.hits_in, kPoints * 9 / 10) << c.name;
    EXPECT_EQ(r.failures, 0) << r.first_failure;
  }
}

TEST(geometry_RayOffset, SpawnRayNeverSelfIntersectsFarFromOrigin) {
  std::uint32_t seed = 200;
  for (const Case& c : cases()) {
    const Result r = run(c, kFar, Method::kErrorBound, false, kPoints, ++seed);
    EXPECT_GT(r.hits_in, kPoints * 9 / 10) << c.name;
    EXPECT_EQ(r.failures, 0) << r.first_failure;
    // Starting outside through an edge is rare (offsets here are ~5 cm on a 3 m body).
    EXPECT_LT(r.left_through_edge, kPoints / 50) << c.name;
  }
}

TEST(geometry_RayOffset, WaechterBinderNeverSelfIntersects) {
  std::uint32_t seed = 300;
  for (const Case& c : cases()) {
    // Near the origin both directions; far away only outward, because its
    // offset (~3e-5 |p|, about 3 m here) steps right through a 1 m sphere.
    const Result near = run(c, glm::vec3(0.0f), Method::kWaechterBinder, false, kPoints / 4, ++seed);
    EXPECT_EQ(near.failures, 0) << near.first_failure;
    const Result far = run(c, kFar, Method::kWaechterBinder, true, kPoints / 4, ++seed);
    EXPECT_EQ(far.failures, 0) << far.first_failure;
  }
}

TEST(geometry_RayOffset, WaechterBinderOffsetsAreThePublishedOnes) {
  const glm::vec3 n(0, 0, 1);
  // Near the origin: a fixed 1/65536 along the normal.
  EXPECT_EQ(offset_ray_origin({0.01f, 0.0f, 0.0f}, n, n), glm::vec3(0.01f, 0.0f, 1.0f / 65536.0f));
  // Far: 256 ULPs per unit normal component, toward w.
  const glm::vec3 p(1.0f, 2.0f, 4.0f);
  const glm::vec3 up = offset_ray_origin(p, n, n);
  EXPECT_EQ(up.x, 1.0f);
  EXPECT_EQ(up.z, 4.0f + 256.0f * std::ldexp(1.0f, 2 - 23));
  const glm::vec3 down = offset_ray_origin(p, n, -n);
  EXPECT_EQ(down.z, 4.0f - 256.0f * std::ldexp(1.0f, 1 - 23));  // ULPs below 4 are half as large
  // Negative coordinates move along the normal too.
  EXPECT_GT(offset_ray_origin({0, 0, -4.0f}, n, n).z, -4.0f);
}

TEST(geometry_RayOffset, ErrorBoundOffsetCoversTheErrorBall) {
  testing::Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    const glm::vec3 p = rng.direction() * std::pow(10.0f, rng.uniform(-3.0f, 5.0f));
    const glm::vec3 n = rng.direction();
    const float err = std::abs(p.x + p.y + p.z) * 1e-6f + 1e-9f;
    const glm::vec3 o = offset_ray_origin(p, n, err, n);
    EXPECT_GE(glm::dot(glm::dvec3(o) - glm::dvec3(p), glm::dvec3(n)), 0.999 * err);
    const glm::vec3 back = offset_ray_origin(p, n, err, -n);
    EXPECT_LE(glm::dot(glm::dvec3(back) - glm::dvec3(p), glm::dvec3(n)), -0.999 * err);
  }
}

TEST(geometry_RayOffset, ShadowRaysBetweenSurfacesAreNotBlockedByTheirEnds) {
  for (const glm::vec3 offset : {glm::vec3(0.0f), kFar}) {
    GeometryScene scene;
    // A floor, a sphere light above it and a disk light to the side, facing each other.
    const auto floor = scene.add_rectangle({offset + glm::vec3(-2, -2, 0), {4, 0, 0}, {0, 4, 0}});
    const auto sphere = scene.add_sphere({offset + glm::vec3(0, 0, 2), 0.5f});
    const auto disk = scene.add_disk({offset + glm::vec3(3, 0, 1), {-1, 0, 0.2f}, 0.7f});
    scene.commit();
    testing::Rng rng(11);
    int blocked = 0, total = 0;
    for (int i = 0; i < 20000; ++i) {
      // A point on the floor found by a camera-like ray.
      const glm::vec3 target = offset + glm::vec3(rng.uniform(-1.9f, 1.9f), rng.uniform(-1.9f, 1.9f), 0.0f);
      const glm::vec3 eye = offset + glm::vec3(0.3f, -0.2f, 5.0f);
      const auto hit = scene.intersect(Ray{eye, glm::normalize(target - eye)});
      if (!hit || hit->shape_index != floor) continue;
      for (const std::uint32_t light : {sphere, disk}) {
        const auto s = scene.sample_shape(light, hit->position, rng.uniform2());
        if (!s) continue;
        // Only points that face the floor point (front side of the light).
        if (glm::dot(s->normal, hit->position - s->position) <= 0.0f) continue;
        if (glm::dot(hit->geometric_normal, s->position - hit->position) <= 0.0f) continue;
        ++total;
        const Ray shadow = spawn_ray_to(*hit, s->position, s->normal, s->position_error);
        if (scene.occluded(shadow)) ++blocked;
      }
    }
    EXPECT_GT(total, 10000);
    EXPECT_EQ(blocked, 0) << "offset " << offset.x;
  }
}

TEST(geometry_RayOffset, ShadowRaysSeeRealBlockers) {
  GeometryScene scene;
  const auto floor = scene.add_rectangle({{-2, -2, 0}, {4, 0, 0}, {0, 4, 0}});
  scene.add_rectangle({{-0.5f, -0.5f, 1}, {1, 0, 0}, {0, 1, 0}});  // blocker at z = 1
  scene.commit();
  const auto hit = scene.intersect(Ray{{0, 0, 0.5f}, {0, 0, -1}});
  ASSERT_TRUE(hit);
  ASSERT_EQ(hit->shape_index, floor);
  EXPECT_TRUE(scene.occluded(spawn_ray_to(*hit, {0, 0, 3})));
  EXPECT_FALSE(scene.occluded(spawn_ray_to(*hit, {0, 0, 0.999f})));
  // Target just beyond the blocker's surface (1 mm): blocked.
  EXPECT_TRUE(scene.occluded(spawn_ray_to(*hit, {0, 0, 1.001f})));
  const Ray r = spawn_ray_to(*hit, {0, 0, 3});
  EXPECT_NEAR(glm::length(r.direction), 1.0f, 1e-6f);
  EXPECT_NEAR(r.tmax, 3.0f, 1e-3f);
  EXPECT_LT(r.tmax, glm::length(glm::vec3(0, 0, 3) - r.origin));
}

}  // namespace
}  // namespace candela
