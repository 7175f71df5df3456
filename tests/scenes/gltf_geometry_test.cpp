// glTF geometry beyond indexed triangle lists: triangle strips and fans,
// sparse accessors, interleaved and quantised attributes, and the errors for
// malformed data (scenes/gltf_topology.h, scenes/gltf_accessor.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "photometry/photometry.h"
#include "scenes/scene.h"
#include "scenes/scene_file_test_support.h"

namespace candela {
namespace {

using nlohmann::json;
using test::contains;
using test::error_of;
using test::gltf_scene;
using test::GltfBuilder;
using test::load;
using test::ScratchDirectory;

// The quad x in [0, 2], z in [0, 3] at y = 0, 6 m^2, seen counter-clockwise from +Y as A, B, C, D.
const glm::vec3 kA{0, 0, 0}, kB{0, 0, 3}, kC{2, 0, 3}, kD{2, 0, 0};
std::vector<float> floats(std::initializer_list<glm::vec3> points) {
  std::vector<float> out;
  for (const auto& p : points) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}
const std::vector<float> kQuad = floats({kA, kB, kC, kD});

// The one shape of a glTF file of one node with a mesh of that primitive.
SceneDescription load_primitive(GltfBuilder& g, const json& primitive) {
  g.add_mesh(primitive);
  g.add_node({{"mesh", 0}}, true);
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", g.gltf_text());
  return load(dir, gltf_scene("model.gltf"));
}

TriangleMesh only_mesh(const SceneDescription& d) {
  EXPECT_EQ(d.shapes.size(), 1u);
  return std::get<TriangleMesh>(d.shapes.at(0).geometry);
}

// Each triangle as its corner positions, rotated to start at the smallest
// corner (the winding kept), in sorted order: equal when two meshes have the
// same triangles facing the same way.
using Corners = std::array<std::array<float, 3>, 3>;
std::vector<Corners> triangles_of(const TriangleMesh& m) {
  std::vector<Corners> out;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    Corners c;
    for (std::size_t k = 0; k < 3; ++k) {
      const glm::vec3 p = m.positions[m.indices[3 * t + k]];
      c[k] = {p.x, p.y, p.z};
    }
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_faces_up(const TriangleMesh& m) {
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::dvec3 n = m.triangle_cross(t);
    EXPECT_GT(n.y, 0.0) << "triangle " << t;
    EXPECT_NEAR(n.x, 0.0, 1e-12) << "triangle " << t;
    EXPECT_NEAR(n.z, 0.0, 1e-12) << "triangle " << t;
  }
}

TEST(GltfGeometry, QuadAsStripAndAsFanGivesTheTrianglesOfTheList) {
  GltfBuilder list;
  const int pos = list.add_floats(kQuad, "VEC3");
  const int idx = list.add_indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, GltfBuilder::kUnsignedByte);
  const auto expected = triangles_of(only_mesh(load_primitive(list, {{"attributes", {{"POSITION", pos}}}, {"indices", idx}})));
  ASSERT_EQ(expected.size(), 2u);

  struct Case {
    const char* name;
    int mode;
    std::vector<float> positions;
    std::vector<std::uint16_t> indices;  // empty: not indexed
  };
  const std::vector<Case> cases{
      {"strip, indexed", 5, kQuad, {1, 2, 0, 3}},  // B C A D: the list's diagonal AC
      {"strip, not indexed", 5, floats({kB, kC, kA, kD}), {}},
      {"fan, indexed", 6, kQuad, {0, 1, 2, 3}},
      {"fan, not indexed", 6, kQuad, {}},
      {"fan, indexed from another corner", 6, kQuad, {2, 3, 0, 1}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    GltfBuilder g;
    json primitive = {{"attributes", {{"POSITION", g.add_floats(c.positions, "VEC3")}}}, {"mode", c.mode}};
    if (!c.indices.empty()) primitive["indices"] = g.add_indices(c.indices, GltfBuilder::kUnsignedShort);
    const SceneDescription d = load_primitive(g, primitive);
    const TriangleMesh& m = only_mesh(d);
    EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
    EXPECT_EQ(m.triangle_count(), 2u);
    EXPECT_NEAR(m.area(), 6.0, 1e-12);
    expect_faces_up(m);
    EXPECT_EQ(triangles_of(m), expected);
  }
}

// The spec's orders (glTF 2.0 section 3.7.2.1): strip triangle i is (v[i], v[i+1+i%2], v[i+2-i%2]),
// fan triangle i is (v[i+1], v[i+2], v[0]).
TEST(GltfGeometry, StripAndFanIndicesFollowTheSpecOrder) {
  {
    GltfBuilder g;
    // A ribbon of 4 triangles along +X, 2 m^2: bottom edge z = 0, top edge z = 1.
    const int pos = g.add_floats(floats({{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0, 1}, {2, 0, 0}, {2, 0, 1}}), "VEC3");
    const TriangleMesh& m = only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"mode", 5}}));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}));
    EXPECT_NEAR(m.area(), 2.0, 1e-12);
    expect_faces_up(m);
  }
  {
    GltfBuilder g;
    // A fan of 3 triangles around the origin: a half hexagon of unit radius facing +Y.
    std::vector<glm::vec3> ring{{0, 0, 0}};
    for (int k = 0; k <= 3; ++k) {
      const double a = std::numbers::pi * k / 3.0;
      ring.push_back({static_cast<float>(std::cos(a)), 0.0f, static_cast<float>(-std::sin(a))});
    }
    const int pos = g.add_floats(floats({ring[0], ring[1], ring[2], ring[3], ring[4]}), "VEC3");
    const TriangleMesh& m = only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"mode", 6}}));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
    EXPECT_NEAR(m.area(), 3.0 * std::sqrt(3.0) / 4.0, 1e-6);
    expect_faces_up(m);
  }
}

// Two quads in one strip, joined by repeating a vertex: the joining triangles are left out (with one warning).
TEST(GltfGeometry, StripJoinedByRepeatedVerticesDropsTheJoiningTriangles) {
  GltfBuilder g;
  const glm::vec3 shift{3, 0, 0};
  const int pos = g.add_floats(floats({kA, kB, kC, kD, kA + shift, kB + shift, kC + shift, kD + shift}), "VEC3");
  const int idx = g.add_indices(std::vector<std::uint32_t>{0, 1, 3, 2, 2, 4, 4, 5, 7, 6}, GltfBuilder::kUnsignedInt);
  const SceneDescription d = load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"mode", 5}});
  const TriangleMesh& m = only_mesh(d);
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_NEAR(m.area(), 12.0, 1e-12);
  expect_faces_up(m);
  EXPECT_TRUE(contains(d.warnings, "meshes[0].primitives[0]: 4 TRIANGLE_STRIP triangles that repeat a vertex"))
      << (d.warnings.empty() ? "no warning" : d.warnings.front());
}

TEST(GltfGeometry, PointsAndLinesAreSkippedWithAWarningNamingMeshAndPrimitive) {
  GltfBuilder g;
  const int pos = g.add_floats(kQuad, "VEC3");
  const int tri = g.add_indices(std::vector<std::uint8_t>{0, 1, 2}, GltfBuilder::kUnsignedByte);
  json primitives = json::array();
  for (int mode = 0; mode <= 3; ++mode) primitives.push_back({{"attributes", {{"POSITION", pos}}}, {"mode", mode}});
  primitives.push_back({{"attributes", {{"POSITION", pos}}}, {"indices", tri}});
  g.doc["meshes"].push_back({{"primitives", primitives}});
  g.add_node({{"mesh", 0}}, true);
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", g.gltf_text());
  const SceneDescription d = load(dir, gltf_scene("model.gltf"));
  EXPECT_EQ(d.shapes.size(), 1u);  // the triangle
  const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
  for (int mode = 0; mode <= 3; ++mode)
    EXPECT_TRUE(contains(d.warnings, "model.gltf: meshes[0].primitives[" + std::to_string(mode) +
                                         "]: skipped: primitive mode " + names[mode]))
        << mode;
}

TEST(GltfGeometry, SparseAccessorMovesOneVertex) {
  GltfBuilder g;
  const int pos = g.add_floats(kQuad, "VEC3");
  const glm::vec3 moved{4, 0, 3};
  g.make_sparse(pos, std::vector<std::uint8_t>{2}, GltfBuilder::kUnsignedByte, floats({moved}));
  const int idx = g.add_indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, GltfBuilder::kUnsignedByte);
  const TriangleMesh& m = only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"indices", idx}}));
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[0], kA);
  EXPECT_EQ(m.positions[1], kB);
  EXPECT_EQ(m.positions[2], moved);
  EXPECT_EQ(m.positions[3], kD);
  EXPECT_NEAR(m.area(), 6.0 + 3.0, 1e-12);  // ABC' (0.5 * 3 * 4) + AC'D (0.5 * 2 * 3)
}

// Sparse data from a byte offset, with UNSIGNED_SHORT and UNSIGNED_INT indices, on normals and texture coordinates.
TEST(GltfGeometry, SparseDataFromByteOffsetsOnEveryAttribute) {
  GltfBuilder g;
  const int pos = g.add_floats(kQuad, "VEC3");
  const int nor = g.add_floats(floats({{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}}), "VEC3");
  const int uv = g.add_floats({0, 0, 0, 1, 1, 1, 1, 0}, "VEC2");
  // Positions: elements 1 and 3 replaced, indices and values after 2 and 12 leading bytes.
  g.make_sparse(pos, std::vector<std::uint16_t>{9999, 1, 3}, GltfBuilder::kUnsignedShort,
                floats({{7, 7, 7}, {0, 0, 5}, {2, 0, 1}}));
  auto& sparse = g.doc["accessors"][static_cast<std::size_t>(pos)]["sparse"];
  sparse["count"] = 2;
  sparse["indices"]["byteOffset"] = 2;
  sparse["values"]["byteOffset"] = 12;
  g.make_sparse(nor, std::vector<std::uint32_t>{0}, GltfBuilder::kUnsignedInt, floats({{0, 0, 1}}));
  g.make_sparse(uv, std::vector<std::uint8_t>{3}, GltfBuilder::kUnsignedByte, std::vector<float>{0.5f, 0.25f});
  const TriangleMesh& m =
      only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}, {"NORMAL", nor}, {"TEXCOORD_0", uv}}}, {"mode", 6}}));
  EXPECT_EQ(m.positions[1], glm::vec3(0, 0, 5));
  EXPECT_EQ(m.positions[2], kC);
  EXPECT_EQ(m.positions[3], glm::vec3(2, 0, 1));
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(m.normals[1], glm::vec3(0, 1, 0));
  EXPECT_EQ(m.uvs[3], glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(m.uvs[2], glm::vec2(1.0f, 1.0f));
}

// Without a buffer view a sparse accessor starts from zeros: all four positions given sparsely,
// or the three that are not the origin, load as the dense accessor does.
TEST(GltfGeometry, SparseOverZerosEqualsTheDenseAccessor) {
  GltfBuilder dense;
  const TriangleMesh expected =
      only_mesh(load_primitive(dense, {{"attributes", {{"POSITION", dense.add_floats(kQuad, "VEC3")}}}, {"mode", 6}}));
  {
    GltfBuilder g;
    const int pos = g.add_accessor(-1, GltfBuilder::kFloat, 4, "VEC3");
    g.make_sparse(pos, std::vector<std::uint32_t>{0, 1, 2, 3}, GltfBuilder::kUnsignedInt, kQuad);
    const TriangleMesh& m = only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"mode", 6}}));
    EXPECT_EQ(m.positions, expected.positions);
    EXPECT_EQ(m.indices, expected.indices);
  }
  {
    GltfBuilder g;
    const int pos = g.add_accessor(-1, GltfBuilder::kFloat, 4, "VEC3");
    g.make_sparse(pos, std::vector<std::uint8_t>{1, 2, 3}, GltfBuilder::kUnsignedByte, floats({kB, kC, kD}));
    const TriangleMesh& m = only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"mode", 6}}));
    EXPECT_EQ(m.positions, expected.positions);
    EXPECT_EQ(m.indices, expected.indices);
  }
}

TEST(GltfGeometry, SparseIndices) {
  GltfBuilder g;
  const int pos = g.add_floats(kQuad, "VEC3");
  const int idx = g.add_indices(std::vector<std::uint8_t>{0, 1, 2, 0, 1, 3}, GltfBuilder::kUnsignedByte);
  g.make_sparse(idx, std::vector<std::uint8_t>{4}, GltfBuilder::kUnsignedByte, std::vector<std::uint8_t>{2});
  const TriangleMesh& m = only_mesh(load_primitive(g, {{"attributes", {{"POSITION", pos}}}, {"indices", idx}}));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_NEAR(m.area(), 6.0, 1e-12);
}

// Positions and normals interleaved in one buffer view (byteStride 24); texture coordinates as
// normalised unsigned bytes, positions of a second primitive as normalised shorts (KHR_mesh_quantization).
TEST(GltfGeometry, InterleavedAndNormalisedAttributes) {
  GltfBuilder g;
  std::vector<float> interleaved;
  for (const auto& p : {kA, kB, kC, kD}) interleaved.insert(interleaved.end(), {p.x, p.y, p.z, 0.0f, 1.0f, 0.0f});
  const int view = g.add_view(interleaved.data(), interleaved.size() * sizeof(float), 24);
  const int pos = g.add_accessor(view, GltfBuilder::kFloat, 4, "VEC3");
  const int nor = g.add_accessor(view, GltfBuilder::kFloat, 4, "VEC3", 12);
  // Two bytes per texture coordinate, 4-byte aligned: stride 4.
  const std::vector<std::uint8_t> uv_bytes{0, 0, 99, 99, 0, 255, 99, 99, 255, 255, 99, 99, 255, 51, 99, 99};
  const int uv = g.add_accessor(g.add_view(uv_bytes.data(), uv_bytes.size(), 4), GltfBuilder::kUnsignedByte, 4, "VEC2", 0,
                                true);
  // x, y, z and 2 bytes of padding (stride 8); -32768 maps to -1 as -32767 does.
  const std::vector<std::int16_t> shorts{0, 0, -32768, 0, 0, 0, 32767, 0, 32767, 0, -32767, 0, 32767, 0, 32767, 0};
  const int qpos = g.add_accessor(g.add_view(shorts.data(), shorts.size() * sizeof(std::int16_t), 8), GltfBuilder::kShort,
                                  4, "VEC3", 0, true);
  g.add_mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nor}, {"TEXCOORD_0", uv}}}, {"mode", 6}});
  g.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", qpos}}}, {"mode", 5}});
  g.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  g.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  g.add_node({{"mesh", 0}}, true);
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", g.gltf_text());
  const SceneDescription d = load(dir, gltf_scene("model.gltf"));
  ASSERT_EQ(d.shapes.size(), 2u);
  const auto& m = std::get<TriangleMesh>(d.shapes[0].geometry);
  EXPECT_EQ(m.positions, (std::vector<glm::vec3>{kA, kB, kC, kD}));
  EXPECT_EQ(m.normals, std::vector<glm::vec3>(4, glm::vec3(0, 1, 0)));
  EXPECT_EQ(m.uvs[1], glm::vec2(0.0f, 1.0f));
  EXPECT_NEAR(m.uvs[3].y, 0.2f, 1e-7f);
  const auto& q = std::get<TriangleMesh>(d.shapes[1].geometry);
  EXPECT_EQ(q.positions, (std::vector<glm::vec3>{{0, 0, -1}, {0, 0, 1}, {1, 0, -1}, {1, 0, 1}}));
  expect_faces_up(q);
}

// The area of the loaded strip mesh, placed by its node and the scene's transform, is the
// analytic one, and an emitting strip keeps the flux pi L A of the same mesh as a triangle list.
TEST(GltfGeometry, EmittingStripKeepsAreaAndFluxOfTheTriangleList) {
  const double nits = 100.0;
  const auto emitter = [&](int mode, bool double_sided) {
    GltfBuilder g;
    json primitive = {{"attributes", {{"POSITION", g.add_floats(kQuad, "VEC3")}}}, {"material", 0}, {"mode", mode}};
    if (mode == 5) primitive["indices"] = g.add_indices(std::vector<std::uint8_t>{0, 1, 3, 2}, GltfBuilder::kUnsignedByte);
    if (mode == 4)
      primitive["indices"] = g.add_indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, GltfBuilder::kUnsignedByte);
    g.add_mesh(primitive);
    g.add_node({{"mesh", 0}, {"scale", {1.5, 1.0, 2.0}}}, true);  // 6 m^2 -> 18 m^2
    g.doc["materials"] = json::array({{{"emissiveFactor", {1.0, 1.0, 1.0}},
                                       {"doubleSided", double_sided},
                                       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", nits}}}}}}});
    ScratchDirectory dir;
    GltfBuilder::write(dir / "lamp.gltf", g.gltf_text());
    const SceneDescription d =
        load(dir, test::scene_with(R"({"type": "gltf", "file": "lamp.gltf", "transform": {"scale": 2}})"));  // 72 m^2
    EXPECT_NEAR(only_mesh(d).area(), 72.0, 1e-9);
    const auto scene = Scene::build(d);
    EXPECT_EQ(scene->lights().size(), 1u);
    return scene->lights().at(0)->luminous_flux().value;
  };
  const double list = emitter(4, false);
  EXPECT_NEAR(list, std::numbers::pi * nits * 72.0, 1e-4 * list);  // Y(1, 1, 1) = 1
  EXPECT_NEAR(emitter(5, false), list, 1e-9 * list);
  EXPECT_NEAR(emitter(6, false), list, 1e-9 * list);
  EXPECT_NEAR(emitter(5, true), 2.0 * list, 1e-9 * list);
}

// --- malformed data: an error naming the file, the mesh / primitive / accessor and what was expected ---

// The quad as an indexed strip with sparse positions; each case breaks it.
struct Broken {
  GltfBuilder g;
  int pos = 0, idx = 0;
  Broken() {
    pos = g.add_floats(kQuad, "VEC3");
    g.make_sparse(pos, std::vector<std::uint8_t>{1, 2}, GltfBuilder::kUnsignedByte, floats({kB, kC}));
    idx = g.add_indices(std::vector<std::uint16_t>{0, 1, 3, 2}, GltfBuilder::kUnsignedShort);
    g.add_mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"mode", 5}});
    g.add_node({{"mesh", 0}}, true);
  }
  json& accessor(int i) { return g.doc["accessors"][static_cast<std::size_t>(i)]; }
  json& sparse() { return accessor(pos)["sparse"]; }
  void set_bin(std::size_t view, std::size_t byte, unsigned char value) {
    g.bin[g.doc["bufferViews"][view]["byteOffset"].get<std::size_t>() + byte] = value;
  }
  std::string error() const {
    ScratchDirectory dir;
    GltfBuilder::write(dir / "broken.gltf", g.gltf_text());
    return error_of(dir, gltf_scene("broken.gltf"));
  }
};

void expect_error(const std::string& m, const std::string& where, const std::string& what) {
  EXPECT_NE(m.find("shapes[0].file"), std::string::npos) << m;
  EXPECT_NE(m.find("broken.gltf: "), std::string::npos) << m;
  EXPECT_NE(m.find(where + ": " + what), std::string::npos) << m;
}

const std::string kPositions = "meshes[0].primitives[0].attributes.POSITION (accessors[0]";
const std::string kIndices = "meshes[0].primitives[0].indices (accessors[1]";

TEST(GltfGeometry, TheUnbrokenFileLoads) {
  Broken b;
  EXPECT_EQ(b.error(), "(no error)");
}

TEST(GltfGeometry, IndexOutOfRangeInAStripIsAnError) {
  Broken b;
  b.set_bin(3, 4, 9);  // the third index (bytes 4-5 of bufferViews[3]): 9 >= 4
  expect_error(b.error(), kIndices + ")", "index 9 (element 2) is not below the vertex count 4");
}

TEST(GltfGeometry, TooFewVerticesForAStripOrFanIsAnError) {
  for (int mode : {5, 6}) {
    Broken b;
    b.g.doc["meshes"][0]["primitives"][0]["mode"] = mode;
    b.accessor(b.idx)["count"] = 2;
    expect_error(b.error(), kIndices + ")",
                 std::string("expected at least 3 vertices for ") + (mode == 5 ? "TRIANGLE_STRIP" : "TRIANGLE_FAN") +
                     ", got 2");
  }
  Broken list;
  list.g.doc["meshes"][0]["primitives"][0]["mode"] = 4;
  expect_error(list.error(), kIndices + ")", "expected a multiple of 3 vertices for TRIANGLES, got 4");
}

TEST(GltfGeometry, UnknownPrimitiveModeIsAnError) {
  Broken b;
  b.g.doc["meshes"][0]["primitives"][0]["mode"] = 7;
  expect_error(b.error(), "meshes[0].primitives[0].mode", "expected a primitive mode from 0 (POINTS) to 6 (TRIANGLE_FAN), got 7");
}

TEST(GltfGeometry, AccessorOverrunningItsBufferViewIsAnError) {
  {
    Broken b;
    b.accessor(b.pos)["count"] = 5;
    expect_error(b.error(), kPositions + ")", "5 elements from byte 0 need 60 bytes, beyond the 48 of bufferViews[0]");
  }
  {
    Broken b;
    b.accessor(b.pos)["byteOffset"] = 4;
    expect_error(b.error(), kPositions + ")", "4 elements from byte 4 need 52 bytes, beyond the 48 of bufferViews[0]");
  }
  {
    Broken b;
    b.accessor(b.idx)["byteOffset"] = 12;
    expect_error(b.error(), kIndices + ")", "byteOffset 12 lies beyond the 8 bytes of bufferViews[3]");
  }
  {
    Broken b;
    b.g.doc["bufferViews"][0]["byteLength"] = 4000;
    expect_error(b.error(), kPositions + ")", "bufferViews[0] (bytes 0 + 4000) lies beyond its buffer");
  }
}

TEST(GltfGeometry, BadByteStrideIsAnError) {
  {
    Broken b;
    b.g.doc["bufferViews"][0]["byteStride"] = 8;  // below the 12 bytes of a float VEC3
    expect_error(b.error(), kPositions + ")",
                 "expected a byteStride that is a multiple of the component size 4 and at least the element size 12, "
                 "but bufferViews[0] has byteStride 8");
  }
  {
    Broken b;
    b.g.doc["bufferViews"][3]["byteStride"] = 4;  // indices are tightly packed
    expect_error(b.error(), kIndices + ")", "expected indices tightly packed (no byteStride), but bufferViews[3] has byteStride 4");
  }
}

TEST(GltfGeometry, SparseIndexOutOfRangeIsAnError) {
  Broken b;
  b.set_bin(1, 1, 4);  // the second sparse index: 4, not below the count 4
  expect_error(b.error(), kPositions + ".sparse.indices)", "index 4 (element 1) is not below the accessor's count 4");
}

TEST(GltfGeometry, SparseIndicesNotStrictlyIncreasingAreAnError) {
  for (int first : {2, 3}) {
    Broken b;
    b.set_bin(1, 0, static_cast<unsigned char>(first));  // {2, 2} or {3, 2}
    expect_error(b.error(), kPositions + ".sparse.indices)",
                 "expected strictly increasing indices, got " + std::to_string(first) + " (element 0) then 2 (element 1)");
  }
}

TEST(GltfGeometry, SparseCountNotMatchingIsAnError) {
  {
    Broken b;
    b.sparse()["count"] = 5;
    expect_error(b.error(), kPositions + ".sparse)", "expected a count from 1 to the accessor's count 4, got 5");
  }
  {
    Broken b;
    b.sparse()["count"] = 3;  // the views hold 2 indices and 2 values
    expect_error(b.error(), kPositions + ".sparse.indices)", "3 sparse indices from byte 0 need 3 bytes, beyond the 2 of bufferViews[1]");
  }
  {
    Broken b;
    b.sparse()["values"]["byteOffset"] = 4;
    expect_error(b.error(), kPositions + ".sparse.values)", "2 sparse values from byte 4 need 28 bytes, beyond the 24 of bufferViews[2]");
  }
  {
    Broken b;
    b.sparse()["count"] = 0;
    expect_error(b.error(), kPositions + ".sparse)", "expected a count from 1 to the accessor's count 4, got 0");
  }
}

TEST(GltfGeometry, SparseOfTheWrongKindIsAnError) {
  {
    Broken b;
    b.sparse()["indices"]["componentType"] = GltfBuilder::kFloat;
    expect_error(b.error(), kPositions + ".sparse.indices)",
                 "expected the componentType UNSIGNED_BYTE (5121), UNSIGNED_SHORT (5123) or UNSIGNED_INT (5125), got 5126");
  }
  {
    Broken b;
    b.sparse()["values"]["bufferView"] = 17;
    expect_error(b.error(), kPositions + ".sparse.values)", "bufferView 17 is out of range (the file has 4 buffer views)");
  }
  {
    Broken b;
    b.sparse()["indices"]["byteOffset"] = -2;
    expect_error(b.error(), kPositions + ".sparse.indices)", "expected a byteOffset >= 0, got -2");
  }
}

TEST(GltfGeometry, AttributeCountsAndIndexTypesAreChecked) {
  {
    Broken b;
    const int nor = b.g.add_floats(floats({{0, 1, 0}, {0, 1, 0}, {0, 1, 0}}), "VEC3");
    b.g.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = nor;
    expect_error(b.error(), "meshes[0].primitives[0].attributes.NORMAL (accessors[2])",
                 "expected 4 normals (one per position), got 3");
  }
  {
    Broken b;
    b.accessor(b.idx)["componentType"] = GltfBuilder::kShort;
    expect_error(b.error(), kIndices + ")", "expected indices of an unsigned integer component type, got component type 5122");
  }
  {
    Broken b;
    b.accessor(b.pos)["type"] = "VEC2";
    expect_error(b.error(), kPositions + ")", "expected an accessor of type VEC3, got VEC2");
  }
}

// tinygltf (2.7) itself rejects an indices accessor without a buffer view, sparse or not:
// still an error naming the accessor, never a crash.
TEST(GltfGeometry, IndicesWithoutABufferViewAreAnError) {
  Broken b;
  b.accessor(b.idx).erase("bufferView");
  b.g.make_sparse(b.idx, std::vector<std::uint8_t>{0, 1, 2, 3}, GltfBuilder::kUnsignedByte,
                  std::vector<std::uint16_t>{0, 1, 3, 2});
  const std::string m = b.error();
  EXPECT_NE(m.find("broken.gltf"), std::string::npos) << m;
  EXPECT_NE(m.find("accessor[1]"), std::string::npos) << m;
}

}  // namespace
}  // namespace candela
