// Ray hits on each shape at known t, position and normal; rays from inside a
// sphere, grazing rays and misses.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geometry/frame.h"
#include "geometry/geometry_scene.h"
#include "geometry/shape_intersection.h"
#include "test_support.h"

namespace candela {
namespace {

void expect_vec_near(const glm::vec3& a, const glm::vec3& b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

void expect_frame_safe(const SurfaceHit& h) {
  EXPECT_NEAR(glm::length(h.geometric_normal), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(h.shading_normal), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(h.tangent), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(h.tangent, h.shading_normal), 0.0f, 1e-6f);
  EXPECT_GT(h.position_error, 0.0f);
}

Ray ray(glm::vec3 o, glm::vec3 d) { return Ray{o, glm::normalize(d)}; }

TEST(geometry_Intersection, Rectangle) {
  GeometryScene scene;
  const Rectangle rect{{-1, -2, 3}, {2, 0, 0}, {0, 4, 0}};  // z = 3, normal +z
  const auto id = scene.add_rectangle(rect);
  scene.commit();
  // Head-on from above and from below: same geometric normal (never flipped).
  for (float sign : {1.0f, -1.0f}) {
    const auto h = scene.intersect(ray({0.5f, 1.0f, 3.0f + 2.0f * sign}, {0, 0, -sign}));
    ASSERT_TRUE(h);
    EXPECT_EQ(h->shape_index, id);
    EXPECT_FLOAT_EQ(h->t, 2.0f);
    expect_vec_near(h->position, {0.5f, 1.0f, 3.0f}, 1e-6f);
    EXPECT_EQ(h->geometric_normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(h->shading_normal, glm::vec3(0, 0, 1));
    expect_vec_near(h->tangent, {1, 0, 0}, 1e-6f);
    // uv along edge1 and edge2 from the corner.
    EXPECT_NEAR(h->uv.x, 0.75f, 1e-6f);
    EXPECT_NEAR(h->uv.y, 0.75f, 1e-6f);
    expect_frame_safe(*h);
  }
  // Oblique: from (0, 0, 5) toward (0.9, -1.9, 3), t = |(0.9, -1.9, -2)|.
  const glm::vec3 o(0, 0, 5), target(0.9f, -1.9f, 3.0f);
  const auto h = scene.intersect(ray(o, target - o));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, glm::length(target - o), 2e-6f);
  expect_vec_near(h->position, target, 2e-6f);
  // Misses: outside the edges, behind the origin, beyond tmax, parallel.
  EXPECT_FALSE(scene.intersect(ray({1.01f, 0, 5}, {0, 0, -1})));
  EXPECT_FALSE(scene.intersect(ray({0, 2.01f, 5}, {0, 0, -1})));
  EXPECT_FALSE(scene.intersect(ray({0, 0, 5}, {0, 0, 1})));
  EXPECT_FALSE(scene.intersect(Ray{{0, 0, 5}, {0, 0, -1}, 0.0f, 1.99f}));
  EXPECT_FALSE(scene.intersect(Ray{{0, 0, 5}, {0, 0, -1}, 2.01f}));
  EXPECT_FALSE(scene.intersect(ray({-5, 0, 3}, {1, 0, 0})));  // in the plane
  // Grazing: 1e-4 rad above the plane, hits at the predicted point.
  const glm::vec3 d = glm::normalize(glm::vec3(1.0f, 0.0f, -1e-4f));
  const auto g = scene.intersect(Ray{{-0.9f, 0.0f, 3.0f + 1e-4f}, d});
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->position.x, 0.1f, 3e-3f);  // height 1e-4 known to 1.2e-7: x to 1.2e-3
  EXPECT_NEAR(g->position.z, 3.0f, 1e-6f);
  EXPECT_TRUE(scene.occluded(ray({0, 0, 5}, {0, 0, -1})));
  EXPECT_FALSE(scene.occluded(ray({0, 0, 5}, {0, 0, -1}), 1.9f));
}

TEST(geometry_Intersection, Disk) {
  GeometryScene scene;
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  const Disk disk{{2, 0, 0}, {3, 3, 0}, 0.5f};  // unnormalized normal on purpose
  const auto id = scene.add_disk(disk);
  scene.commit();
  // Along the normal through the center.
  auto h = scene.intersect(ray(glm::vec3(2, 0, 0) + 4.0f * n, -n));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, id);
  EXPECT_NEAR(h->t, 4.0f, 1e-6f);
  expect_vec_near(h->position, {2, 0, 0}, 1e-6f);
  expect_vec_near(h->geometric_normal, n, 1e-7f);
  EXPECT_NEAR(h->uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(h->uv.y, 0.5f, 1e-6f);
  expect_frame_safe(*h);
  // From behind: the normal still points along +n.
  h = scene.intersect(ray(glm::vec3(2, 0, 0) - 4.0f * n + glm::vec3(0, 0, 0.3f), n));
  ASSERT_TRUE(h);
  expect_vec_near(h->geometric_normal, n, 1e-7f);
  expect_vec_near(h->position, {2, 0, 0.3f}, 1e-6f);
  EXPECT_NEAR(h->t, 4.0f, 1e-6f);
  // Exact edge: radius 0.5 along z is inside at 0.4999, outside at 0.5001.
  EXPECT_TRUE(scene.intersect(ray(glm::vec3(2, 0, 0.4999f) + n, -n)));
  EXPECT_FALSE(scene.intersect(ray(glm::vec3(2, 0, 0.5001f) + n, -n)));
  // A disk is round, not a polygon: points at radius 0.49999 in many directions hit.
  const Frame f = Frame::from_normal(n);
  for (int k = 0; k < 360; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 360.0;
    const glm::vec3 in = glm::vec3(2, 0, 0) + 0.49999f * (static_cast<float>(std::cos(a)) * f.tangent +
                                                         static_cast<float>(std::sin(a)) * f.bitangent);
    const glm::vec3 out = glm::vec3(2, 0, 0) + 0.50001f * (static_cast<float>(std::cos(a)) * f.tangent +
                                                          static_cast<float>(std::sin(a)) * f.bitangent);
    EXPECT_TRUE(scene.intersect(ray(in + n, -n))) << k;
    EXPECT_FALSE(scene.intersect(ray(out + n, -n))) << k;
  }
  // Parallel to the plane: miss.
  EXPECT_FALSE(scene.intersect(ray({2, 0, -3}, {0, 0, 1})));
}

TEST(geometry_Intersection, SphereFromOutsideInsideAndGrazing) {
  GeometryScene scene;
  const Sphere sphere{{1, 2, 3}, 2.0f};
  const auto id = scene.add_sphere(sphere);
  scene.commit();
  // From outside along -x: hits the near side at x = 3.
  auto h = scene.intersect(ray({10, 2, 3}, {-1, 0, 0}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, id);
  EXPECT_FLOAT_EQ(h->t, 7.0f);
  expect_vec_near(h->position, {3, 2, 3}, 1e-6f);
  expect_vec_near(h->geometric_normal, {1, 0, 0}, 1e-7f);
  expect_frame_safe(*h);
  // uv: phi = 0, theta = pi/2.
  EXPECT_NEAR(h->uv.x, 0.0f, 1e-6f);
  EXPECT_NEAR(h->uv.y, 0.5f, 1e-6f);
  // From the center: t = r, outward normal equal to the direction (not flipped).
  testing::Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 d = rng.direction();
    h = scene.intersect(Ray{sphere.center, d});
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 2.0f, 1e-6f);
    expect_vec_near(h->geometric_normal, d, 1e-6f);
    EXPECT_NEAR(glm::length(h->position - sphere.center), 2.0f, 1e-6f);
  }
  // From an off-center inside point: far root. Origin (1, 2, 4.5), +z: t = 0.5.
  h = scene.intersect(ray({1, 2, 4.5f}, {0, 0, 1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 0.5f, 1e-6f);
  expect_vec_near(h->geometric_normal, {0, 0, 1}, 1e-7f);
  // Pole: dp/du vanishes, the tangent still forms a frame.
  expect_frame_safe(*h);
  EXPECT_NEAR(h->uv.y, 0.0f, 1e-6f);
  // -z through the whole sphere: near hit at z = 5.
  h = scene.intersect(ray({1, 2, 10}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 5.0f);
  // tmin past the near side gives the far side.
  h = scene.intersect(Ray{{1, 2, 10}, {0, 0, -1}, 5.5f});
  ASSERT_TRUE(h);
  EXPECT_FLOAT_EQ(h->t, 9.0f);
  expect_vec_near(h->geometric_normal, {0, 0, -1}, 1e-7f);
  // Grazing: rays at distance r (1 -+ 1e-4) from the center along x.
  const auto in = scene.intersect(ray({-10, 2.0f + 2.0f * (1.0f - 1e-4f), 3}, {1, 0, 0}));
  ASSERT_TRUE(in);
  // Half-chord sqrt(r^2 - b^2) = r sqrt(2e-4 - 1e-8).
  const double half_chord = 2.0 * std::sqrt(1.0 - std::pow(1.0 - 1e-4, 2));
  EXPECT_NEAR(in->t, 11.0 - half_chord, 2e-5);
  EXPECT_NEAR(glm::length(in->position - sphere.center), 2.0f, 1e-6f);
  EXPECT_FALSE(scene.intersect(ray({-10, 2.0f + 2.0f * (1.0f + 1e-4f), 3}, {1, 0, 0})));
  // Misses behind and beside.
  EXPECT_FALSE(scene.intersect(ray({10, 2, 3}, {1, 0, 0})));
  EXPECT_FALSE(scene.intersect(ray({10, 5, 3}, {-1, 0, 0})));
  EXPECT_TRUE(scene.occluded(ray({10, 2, 3}, {-1, 0, 0})));
  EXPECT_FALSE(scene.occluded(ray({10, 2, 3}, {-1, 0, 0}), 6.9f));
}

TEST(geometry_Intersection, SphereIsExactNotTessellated) {
  // Points just inside / outside the silhouette at many angles around the axis.
  GeometryScene scene;
  scene.add_sphere({{0, 0, 0}, 1.0f});
  scene.commit();
  for (int k = 0; k < 720; ++k) {
    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / 720.0f;
    const glm::vec3 radial(std::cos(a), std::sin(a), 0.0f);
    EXPECT_TRUE(scene.intersect(ray(0.99999f * radial + glm::vec3(0, 0, 5), {0, 0, -1}))) << k;
    EXPECT_FALSE(scene.intersect(ray(1.00001f * radial + glm::vec3(0, 0, 5), {0, 0, -1}))) << k;
  }
}

TEST(geometry_Intersection, SmallFarSphereIsAccurate) {
  // The naive b^2 - ac discriminant loses everything here; the robust one does not.
  GeometryScene scene;
  scene.add_sphere({{0, 0, 0}, 1e-3f});
  scene.commit();
  const auto h = scene.intersect(ray({0, 5e-4f, 1e4f}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->position.z, std::sqrt(1e-6 - 25e-8), 1e-7);
  EXPECT_NEAR(h->t, 1e4 - std::sqrt(1e-6 - 25e-8), 1e-3);
}

TEST(geometry_Intersection, MeshAttributes) {
  GeometryScene scene;
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  mesh.indices = {0, 1, 2};
  mesh.normals = {{0, 0, 1}, glm::normalize(glm::vec3(1, 0, 1)), {0, 0, 0}};  // one is zero
  mesh.uvs = {{0, 0}, {0, 1}, {1, 0}};  // u runs along +y, v along +x
  const auto id = scene.add_mesh(mesh);
  scene.commit();
  const auto h = scene.intersect(ray({0.5f, 0.5f, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, id);
  EXPECT_EQ(h->primitive_index, 0u);
  EXPECT_FLOAT_EQ(h->t, 1.0f);
  expect_vec_near(h->position, {0.5f, 0.5f, 0}, 1e-6f);
  EXPECT_EQ(h->geometric_normal, glm::vec3(0, 0, 1));
  // b = (0.5, 0.25, 0.25): shading normal = normalize(0.5 z + 0.25 n1).
  const glm::vec3 expected_ns = glm::normalize(0.5f * glm::vec3(0, 0, 1) + 0.25f * mesh.normals[1]);
  expect_vec_near(h->shading_normal, expected_ns, 1e-6f);
  EXPECT_NEAR(h->uv.x, 0.25f, 1e-6f);
  EXPECT_NEAR(h->uv.y, 0.25f, 1e-6f);
  // dp/du = +y (orthogonal to the shading normal already, no x or z part).
  expect_vec_near(h->tangent, {0, 1, 0}, 1e-6f);
  expect_frame_safe(*h);
  // Near the vertex whose normal is zero the shading normal stays finite and unit.
  const auto h2 = scene.intersect(ray({0.001f, 1.998f, 1}, {0, 0, -1}));
  ASSERT_TRUE(h2);
  expect_frame_safe(*h2);
  // Back side: same geometric normal.
  const auto h3 = scene.intersect(ray({0.5f, 0.5f, -1}, {0, 0, 1}));
  ASSERT_TRUE(h3);
  EXPECT_EQ(h3->geometric_normal, glm::vec3(0, 0, 1));
  EXPECT_FALSE(scene.intersect(ray({1.1f, 1.1f, 1}, {0, 0, -1})));
}

TEST(geometry_Intersection, MeshWindingDefinesTheNormal) {
  GeometryScene scene;
  scene.add_mesh({{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {0, 1, 2}, {}, {}});  // clockwise from +z
  scene.commit();
  const auto h = scene.intersect(ray({0.2f, 0.2f, 1}, {0, 0, -1}));
  ASSERT_TRUE(h);
  EXPECT_EQ(h->geometric_normal, glm::vec3(0, 0, -1));
  EXPECT_EQ(h->shading_normal, glm::vec3(0, 0, -1));
}

TEST(geometry_Intersection, ReferenceRoutinesAgreeWithTheScene) {
  // The double-precision reference routines against the Embree scene.
  const Rectangle rect{{-1, -1, 0}, {2, 0, 0.5f}, {0, 2, 0}};
  const Disk disk{{0, 0, 3}, {0.2f, 0.1f, 1.0f}, 1.2f};
  const Sphere sphere{{0, 0, -4}, 1.5f};
  GeometryScene scene;
  scene.add_rectangle(rect);
  scene.add_disk(disk);
  scene.add_sphere(sphere);
  scene.commit();
  testing::Rng rng(3);
  int hits = 0, disagreements = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 o = 8.0f * rng.direction();
    const glm::vec3 target(rng.uniform(-1.5f, 1.5f), rng.uniform(-1.5f, 1.5f), rng.uniform(-5.5f, 3.5f));
    const Ray r = ray(o, target - o);
    const glm::dvec3 od(r.origin), dd(r.direction);
    double best = 1e30;
    int best_shape = -1;
    if (auto t = intersect_rectangle(rect, od, dd, 0, 1e30); t && t->t < best) best = t->t, best_shape = 0;
    if (auto t = intersect_disk(disk, od, dd, 0, 1e30); t && *t < best) best = *t, best_shape = 1;
    if (auto t = intersect_sphere(sphere, od, dd, 0, 1e30); t && *t < best) best = *t, best_shape = 2;
    const auto h = scene.intersect(r);
    // A ray through an edge may go either way in float; count disagreements.
    if (best_shape < 0 || !h || static_cast<int>(h->shape_index) != best_shape) {
      if (best_shape >= 0 || h) ++disagreements;
      continue;
    }
    ++hits;
    EXPECT_NEAR(h->t, best, 1e-5 * best) << i;
  }
  EXPECT_LE(disagreements, 2);
  EXPECT_GT(hits, 5000);
}

}  // namespace
}  // namespace candela
