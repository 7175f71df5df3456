#include "geometry/geometry_scene.h"

#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.h"

namespace candela {
namespace {

static_assert(!std::is_copy_constructible_v<GeometryScene>);
static_assert(std::is_nothrow_move_constructible_v<GeometryScene>);
static_assert(std::is_nothrow_move_assignable_v<GeometryScene>);

GeometryScene mixed_scene() {
  GeometryScene scene;
  scene.add_rectangle({{-5, -5, 0}, {10, 0, 0}, {0, 10, 0}});
  scene.add_sphere({{0, 0, 1}, 1.0f});
  scene.add_disk({{3, 0, 1}, {-1, 0, 0}, 0.5f});
  scene.add_mesh({{{-3, -1, 0.5f}, {-3, 1, 0.5f}, {-3, 0, 2}}, {0, 1, 2}, {}, {}});
  return scene;
}

TEST(geometry_GeometryScene, ShapeIndicesAreSequentialAndShapesKept) {
  GeometryScene scene = mixed_scene();
  EXPECT_EQ(scene.shape_count(), 4u);
  EXPECT_EQ(shape_kind(scene.shape(0)), "rectangle");
  EXPECT_EQ(shape_kind(scene.shape(1)), "sphere");
  EXPECT_EQ(shape_kind(scene.shape(2)), "disk");
  EXPECT_EQ(shape_kind(scene.shape(3)), "triangle mesh");
  EXPECT_THROW(scene.shape(4), std::out_of_range);
}

TEST(geometry_GeometryScene, QueriesRequireCommit) {
  GeometryScene scene = mixed_scene();
  EXPECT_FALSE(scene.committed());
  EXPECT_EQ(scene.embree_scene(), nullptr);
  EXPECT_THROW(scene.intersect(Ray{}), std::logic_error);
  EXPECT_THROW(scene.occluded(Ray{}), std::logic_error);
  EXPECT_THROW(scene.sample_shape(0, {0, 0, 5}, {0.5f, 0.5f}), std::logic_error);
  scene.commit();
  EXPECT_TRUE(scene.committed());
  EXPECT_THROW(scene.sample_shape(9, {0, 0, 5}, {0.5f, 0.5f}), std::out_of_range);
}

TEST(geometry_GeometryScene, EmptySceneMissesEverything) {
  GeometryScene scene;
  scene.commit();
  EXPECT_FALSE(scene.intersect(Ray{{0, 0, 0}, {0, 0, 1}}));
  EXPECT_FALSE(scene.occluded(Ray{{0, 0, 0}, {0, 0, 1}}));
}

TEST(geometry_GeometryScene, MovedSceneKeepsWorking) {
  GeometryScene a = mixed_scene();
  a.commit();
  GeometryScene b = std::move(a);
  auto h = b.intersect(Ray{{0, 0, 5}, {0, 0, -1}});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, 1u);
  EXPECT_FLOAT_EQ(h->t, 3.0f);
  GeometryScene c;
  c = std::move(b);
  h = c.intersect(Ray{{0, 0, 5}, {0, 0, -1}});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, 1u);
  // Each scene owns its device: two scenes at once are independent.
  GeometryScene d = mixed_scene();
  d.commit();
  EXPECT_NE(c.embree_device(), d.embree_device());
}

TEST(geometry_GeometryScene, ConcurrentQueriesMatchSerialOnes) {
  GeometryScene scene = mixed_scene();
  scene.commit();
  constexpr int kRays = 20000;
  std::vector<Ray> rays;
  testing::Rng rng(9);
  for (int i = 0; i < kRays; ++i) rays.push_back(Ray{{rng.uniform(-4, 4), rng.uniform(-4, 4), 4}, rng.direction()});
  std::vector<float> serial(kRays), parallel(kRays);
  for (int i = 0; i < kRays; ++i) {
    const auto h = scene.intersect(rays[static_cast<std::size_t>(i)]);
    serial[static_cast<std::size_t>(i)] = h ? h->t + 1000.0f * static_cast<float>(h->shape_index) : -1.0f;
  }
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = t; i < kRays; i += 4) {
        const auto h = scene.intersect(rays[static_cast<std::size_t>(i)]);
        parallel[static_cast<std::size_t>(i)] = h ? h->t + 1000.0f * static_cast<float>(h->shape_index) : -1.0f;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(serial, parallel);
}

TEST(geometry_GeometryScene, EmbreeSceneCanBeTracedDirectly) {
  GeometryScene scene = mixed_scene();
  scene.commit();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = 0.0f;
  rh.ray.org_y = 0.0f;
  rh.ray.org_z = 5.0f;
  rh.ray.dir_z = -1.0f;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = 1e30f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene.embree_scene(), &context, &rh);
  EXPECT_EQ(rh.hit.geomID, 1u);  // the sphere: geometry ID == shape index
  EXPECT_FLOAT_EQ(rh.ray.tfar, 3.0f);
  // A ray that passes beside the sphere hits the floor rectangle.
  rh.ray.org_x = 4.0f;
  rh.ray.org_y = 4.0f;
  rh.ray.tfar = 1e30f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene.embree_scene(), &context, &rh);
  EXPECT_EQ(rh.hit.geomID, 0u);
  EXPECT_FLOAT_EQ(rh.ray.tfar, 5.0f);
}

TEST(geometry_GeometryScene, NearestOfSeveralShapes) {
  GeometryScene scene = mixed_scene();
  scene.commit();
  // Along +x at z = 1: sphere surface at x = 1... from x = 2 the disk at x = 3 is first.
  auto h = scene.intersect(Ray{{2, 0, 1}, {1, 0, 0}});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, 2u);
  EXPECT_FLOAT_EQ(h->t, 1.0f);
  EXPECT_EQ(h->geometric_normal, glm::vec3(-1, 0, 0));
  h = scene.intersect(Ray{{-2, 0, 1}, {-1, 0, 0}});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, 3u);
  EXPECT_FLOAT_EQ(h->t, 1.0f);
  h = scene.intersect(Ray{{2, 0, 1}, {-1, 0, 0}});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->shape_index, 1u);
  EXPECT_FLOAT_EQ(h->t, 1.0f);
}

}  // namespace
}  // namespace candela
