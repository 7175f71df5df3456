#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "geometry/geometry_scene.h"
#include "geometry/shape.h"

namespace candela {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Runs f, expects std::invalid_argument whose message contains every needle.
template <class F>
void expect_invalid(F&& f, std::initializer_list<const char*> needles) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const char* needle : needles) {
      EXPECT_NE(what.find(needle), std::string::npos) << "message: " << what;
    }
  }
}

TEST(geometry_ShapeValidation, AreasAreExact) {
  EXPECT_DOUBLE_EQ((Rectangle{{1, 2, 3}, {2, 0, 0}, {0, 0, 3}}.area()), 6.0);
  // A parallelogram: |e1 x e2|.
  EXPECT_DOUBLE_EQ((Rectangle{{0, 0, 0}, {2, 0, 0}, {1, 3, 0}}.area()), 6.0);
  EXPECT_DOUBLE_EQ((Disk{{0, 0, 0}, {0, 0, 2}, 0.5f}.area()), std::numbers::pi * 0.25);
  EXPECT_DOUBLE_EQ((Sphere{{0, 0, 0}, 2.0f}.area()), 16.0 * std::numbers::pi);
  TriangleMesh mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 4}}, {0, 1, 2, 0, 1, 3}, {}, {}};
  EXPECT_DOUBLE_EQ(mesh.area(), 0.5 + 2.0);
  // Orientations.
  EXPECT_EQ((Rectangle{{0, 0, 0}, {0, 2, 0}, {3, 0, 0}}.normal()), glm::vec3(0, 0, -1));
  EXPECT_EQ(glm::vec3(glm::normalize(mesh.triangle_cross(0))), glm::vec3(0, 0, 1));
}

TEST(geometry_ShapeValidation, RectangleErrors) {
  expect_invalid([] { Rectangle{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}.validate(); },
                 {"Rectangle", "zero area"});
  expect_invalid([] { Rectangle{{0, 0, 0}, {0, 0, 0}, {0, 1, 0}}.validate(); },
                 {"Rectangle", "zero area"});
  expect_invalid([] { Rectangle{{kNan, 0, 0}, {1, 0, 0}, {0, 1, 0}}.validate(); },
                 {"Rectangle", "finite"});
  EXPECT_NO_THROW((Rectangle{{0, 0, 0}, {1, 0, 0}, {0, 1e-3f, 0}}.validate()));
}

TEST(geometry_ShapeValidation, DiskErrors) {
  expect_invalid([] { Disk{{0, 0, 0}, {0, 0, 1}, -1.0f}.validate(); }, {"Disk", "radius", "-1"});
  expect_invalid([] { Disk{{0, 0, 0}, {0, 0, 1}, kNan}.validate(); }, {"Disk", "radius", "nan"});
  expect_invalid([] { Disk{{0, 0, 0}, {0, 0, 1}, 0.0f}.validate(); }, {"Disk", "radius"});
  expect_invalid([] { Disk{{0, 0, 0}, {0, 0, 1}, kInf}.validate(); }, {"Disk", "radius"});
  expect_invalid([] { Disk{{0, 0, 0}, {0, 0, 0}, 1.0f}.validate(); }, {"Disk", "normal", "zero"});
  expect_invalid([] { Disk{{0, 0, 0}, {kNan, 0, 1}, 1.0f}.validate(); }, {"Disk", "normal"});
  expect_invalid([] { Disk{{0, kInf, 0}, {0, 0, 1}, 1.0f}.validate(); }, {"Disk", "center"});
}

TEST(geometry_ShapeValidation, SphereErrors) {
  expect_invalid([] { Sphere{{0, 0, 0}, -2.0f}.validate(); }, {"Sphere", "radius", "-2"});
  expect_invalid([] { Sphere{{0, 0, 0}, kNan}.validate(); }, {"Sphere", "radius"});
  expect_invalid([] { Sphere{{0, 0, 0}, 0.0f}.validate(); }, {"Sphere", "radius"});
  expect_invalid([] { Sphere{{kNan, 0, 0}, 1.0f}.validate(); }, {"Sphere", "center"});
}

TEST(geometry_ShapeValidation, MeshErrors) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  expect_invalid([&] { TriangleMesh{p, {0, 1, 3}, {}, {}}.validate(); },
                 {"TriangleMesh", "index 3", "triangle 0", "out of range", "3 positions"});
  expect_invalid([&] { TriangleMesh{p, {0, 1}, {}, {}}.validate(); },
                 {"TriangleMesh", "multiple of 3"});
  expect_invalid([&] { TriangleMesh{{{0, 0, 0}, {kNan, 0, 0}, {0, 1, 0}}, {0, 1, 2}, {}, {}}.validate(); },
                 {"TriangleMesh", "position 1", "not finite"});
  expect_invalid([&] { TriangleMesh{p, {0, 1, 2}, {{0, 0, 1}}, {}}.validate(); },
                 {"TriangleMesh", "normals"});
  expect_invalid([&] { TriangleMesh{p, {0, 1, 2}, {{0, 0, 1}, {0, 0, 1}, {kNan, 0, 1}}, {}}.validate(); },
                 {"TriangleMesh", "normal 2"});
  expect_invalid([&] { TriangleMesh{p, {0, 1, 2}, {}, {{0, 0}}}.validate(); },
                 {"TriangleMesh", "uvs"});
  EXPECT_NO_THROW((TriangleMesh{p, {0, 1, 2}, {}, {}}.validate()));
}

TEST(geometry_ShapeValidation, SceneValidatesEveryShape) {
  GeometryScene scene;
  expect_invalid([&] { scene.add_sphere({{0, 0, 0}, -1.0f}); }, {"Sphere", "radius"});
  expect_invalid([&] { scene.add_disk({{0, 0, 0}, {0, 0, 0}, 1.0f}); }, {"Disk", "normal"});
  expect_invalid([&] { scene.add_rectangle({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}); }, {"zero area"});
  expect_invalid([&] { scene.add_mesh({{{0, 0, 0}}, {0, 0, 1}, {}, {}}); }, {"out of range"});
  expect_invalid([&] { scene.add_mesh({}); }, {"no triangles"});
  expect_invalid([&] { scene.add_mesh({{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {0, 1, 2, 0, 0, 1}, {}, {}}); },
                 {"all 2 triangles are degenerate"});
  EXPECT_EQ(scene.shape_count(), 0u);  // nothing half-added
  EXPECT_TRUE(scene.warnings().empty());
  EXPECT_EQ(scene.add_sphere({{0, 0, 0}, 1.0f}), 0u);
  scene.commit();
  EXPECT_THROW(scene.add_sphere({{0, 0, 0}, 1.0f}), std::logic_error);
  EXPECT_THROW(scene.commit(), std::logic_error);
}

TEST(geometry_ShapeValidation, DegenerateTrianglesAreDroppedAndReported) {
  // Triangles: 0 good, 1 repeated index, 2 collinear, 3 good (area 2), 4 coincident points.
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {0, 0, 2}, {0, 2, 0}, {2, 0, 0}};
  mesh.indices = {0, 1, 2, /**/ 0, 0, 1, /**/ 0, 1, 3, /**/ 0, 4, 5, /**/ 1, 3, 6};
  const CleanedMesh cleaned = drop_degenerate_triangles(mesh);
  ASSERT_EQ(cleaned.mesh.triangle_count(), 2u);
  EXPECT_EQ(cleaned.source_triangle, (std::vector<std::uint32_t>{0, 3}));
  ASSERT_EQ(cleaned.warnings.size(), 3u);
  EXPECT_NE(cleaned.warnings[0].find("triangle 1"), std::string::npos);
  EXPECT_NE(cleaned.warnings[1].find("triangle 2"), std::string::npos);
  EXPECT_NE(cleaned.warnings[2].find("triangle 4"), std::string::npos);
  EXPECT_NE(cleaned.warnings[0].find("zero area"), std::string::npos);

  GeometryScene scene;
  scene.add_sphere({{10, 10, 10}, 1.0f});
  const std::uint32_t id = scene.add_mesh(mesh);
  scene.commit();
  ASSERT_EQ(scene.warnings().size(), 3u);
  EXPECT_NE(scene.warnings()[2].find("shape 1"), std::string::npos);
  EXPECT_NE(scene.warnings()[2].find("triangle 4"), std::string::npos);
  EXPECT_DOUBLE_EQ(scene.shape_area(id), 0.5 + 2.0);
  // Hits report the triangle index of the mesh as given.
  const auto hit = scene.intersect(Ray{{1.0f, 0.1f, 0.1f}, {-1, 0, 0}});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->shape_index, id);
  EXPECT_EQ(hit->primitive_index, 3u);
  EXPECT_FLOAT_EQ(hit->t, 1.0f);
  const auto hit0 = scene.intersect(Ray{{0.2f, 0.2f, 1.0f}, {0, 0, -1}});
  ASSERT_TRUE(hit0);
  EXPECT_EQ(hit0->primitive_index, 0u);
  // Samples too.
  for (float u = 0.0f; u < 1.0f; u += 0.01f) {
    const AreaSample s = scene.sample_shape_area(id, {u, 0.5f});
    EXPECT_TRUE(s.primitive_index == 0u || s.primitive_index == 3u);
  }
}

}  // namespace
}  // namespace candela
