// Renders glTF assets the tests write themselves (a quad with a checker or an emissive texture, the PNG made
// with the project's writer) and checks the luminance the path tracer sees against the texels' values.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "imaging/png_writer.h"
#include "imaging/scratch_directory.h"
#include "integrators/renderer.h"
#include "scenes/gltf_builder.h"
#include "scenes/scene_loader.h"
#include "textures/srgb_transfer.h"

namespace candela {
namespace {

using test::GltfBuilder;
using test::ScratchDirectory;

std::vector<unsigned char> file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A grey PNG of w x h code values (row-major from the top row).
std::vector<unsigned char> grey_png(const ScratchDirectory& dir, int w, int h, const std::vector<std::uint8_t>& v) {
  Rgb8Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t c = v[static_cast<std::size_t>(y * w + x)];
      image.set_pixel(x, y, {c, c, c});
    }
  write_png(dir / "texture.png", image);
  return file_bytes(dir / "texture.png");
}

// The quad [-1, 1]^2 at z = 0 facing +z, uv = ((x + 1) / 2, (1 - y) / 2): texel row 0 at the top (+y).
void add_quad(GltfBuilder& g) {
  const int pos = g.add_floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
  const int nrm = g.add_floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = g.add_floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int idx = g.add_indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, GltfBuilder::kUnsignedShort);
  g.add_mesh({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}}, {"indices", idx}, {"material", 0}});
  g.add_node({{"mesh", 0}}, true);
}

// The image as a buffer view of the .glb (the PNG embedded in the binary chunk).
void embed_image(GltfBuilder& g, const std::vector<unsigned char>& png) {
  const int view = g.add_view(png.data(), png.size());
  g.doc["images"] = nlohmann::json::array({{{"bufferView", view}, {"mimeType", "image/png"}}});
}

struct Rendered {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Film> film;
};

// The camera looks down -z at the quad, which fills its n x n image exactly.
Rendered render(const ScratchDirectory& dir, const std::string& model, const std::string& lights, int n, int spp,
                int max_depth) {
  const double h = 4.0, fov = 2.0 * std::atan(1.0 / h) * 180.0 / std::numbers::pi;
  GltfBuilder::write(dir / "scene.json", R"({"camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": )" +
                                              std::to_string(fov) + R"(}, "shapes": [{"type": "gltf", "file": ")" + model +
                                              R"("}], "lights": )" + lights + "}");
  const SceneDescription d = load_scene_file((dir / "scene.json").string());
  for (const auto& w : d.warnings) ADD_FAILURE() << "unexpected warning: " << w;
  Rendered r{Scene::build(d), std::make_unique<Film>(n, n)};
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, n, n);
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = max_depth;
  s.seed = 7;
  render_image(*r.scene, camera, s, *r.film, {});
  return r;
}

double y_of(const Film& f, int x, int y) {
  double xyz[3];
  f.xyz(x, y, xyz);
  return xyz[1];
}

constexpr const char* kEnvironment = R"([{"type": "environment", "spectrum": "D65", "luminance": 100}])";

// Mean and standard error of the film's Y over the pixels for which in_cell(x, y) holds.
struct CellMean {
  double mean = 0.0, sigma = 0.0;
};
template <class F>
CellMean cell_mean(const Film& f, int n, F in_cell) {
  CellMean m;
  int count = 0;
  double var = 0.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (in_cell(x, y)) {
        m.mean += y_of(f, x, y);
        var += f.y_standard_error(x, y) * f.y_standard_error(x, y);
        ++count;
      }
  m.mean /= count;
  m.sigma = std::sqrt(var) / count;
  return m;
}

// A 2 x 2 checker (bright top-left and bottom-right), NEAREST: under a uniform environment of luminance L a
// Lambertian quad of grey reflectance rho has luminance rho L, with rho the sRGB-decoded texel (a grey's
// upsampled reflectance is the constant rho).
TEST(TexturedGltfRender, CheckerBaseColourSetsTheLuminanceOfEachCell) {
  ScratchDirectory dir;
  GltfBuilder g;
  add_quad(g);
  embed_image(g, grey_png(dir, 2, 2, {230, 60, 60, 230}));
  g.doc["samplers"] = nlohmann::json::array({{{"magFilter", 9728}, {"minFilter", 9728}}});
  g.doc["textures"] = nlohmann::json::array({{{"source", 0}, {"sampler", 0}}});
  g.doc["materials"] = nlohmann::json::array(
      {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.0}}}}});
  GltfBuilder::write(dir / "checker.glb", g.glb_bytes());
  const int n = 8;
  const Rendered r = render(dir, "checker.glb", kEnvironment, n, 64, 1);
  const double bright = srgb_to_linear(230.0 / 255.0), dark = srgb_to_linear(60.0 / 255.0);
  const auto is_bright = [&](int x, int y) { return (x < n / 2) == (y < n / 2); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double expected = 100.0 * (is_bright(x, y) ? bright : dark);
      EXPECT_LT(std::abs(y_of(*r.film, x, y) - expected), 4.0 * r.film->y_standard_error(x, y))
          << x << "," << y << ": " << y_of(*r.film, x, y) << " +- " << r.film->y_standard_error(x, y) << ", expected "
          << expected;
    }
  const CellMean b = cell_mean(*r.film, n, is_bright);
  const CellMean d = cell_mean(*r.film, n, [&](int x, int y) { return !is_bright(x, y); });
  const double ratio = b.mean / d.mean;
  const double ratio_sigma = ratio * std::hypot(b.sigma / b.mean, d.sigma / d.mean);
  EXPECT_LT(std::abs(ratio - bright / dark), 4.0 * ratio_sigma) << ratio << " +- " << ratio_sigma;
  EXPECT_GT(ratio_sigma, 0.0);
}

// KHR_texture_transform at render level: offset (0.5, 0) with REPEAT moves the checker by one cell, so each cell
// gets the other reflectance.
TEST(TexturedGltfRender, TextureTransformOffsetShiftsTheChecker) {
  ScratchDirectory dir;
  GltfBuilder g;
  add_quad(g);
  grey_png(dir, 2, 2, {230, 60, 60, 230});
  g.doc["images"] = nlohmann::json::array({{{"uri", "texture.png"}}});  // an external file
  g.doc["samplers"] = nlohmann::json::array({{{"magFilter", 9728}, {"wrapS", 10497}, {"wrapT", 10497}}});
  g.doc["textures"] = nlohmann::json::array({{{"source", 0}, {"sampler", 0}}});
  g.doc["extensionsUsed"] = nlohmann::json::array({"KHR_texture_transform"});
  g.doc["materials"] = nlohmann::json::array(
      {{{"pbrMetallicRoughness",
         {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0.0}}}}}}}},
          {"metallicFactor", 0.0}}}}});
  GltfBuilder::write(dir / "shifted.gltf", g.gltf_text());
  const int n = 4;
  const Rendered r = render(dir, "shifted.gltf", kEnvironment, n, 64, 1);
  const double bright = srgb_to_linear(230.0 / 255.0), dark = srgb_to_linear(60.0 / 255.0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const bool was_bright = (x < n / 2) == (y < n / 2);
      const double expected = 100.0 * (was_bright ? dark : bright);
      EXPECT_LT(std::abs(y_of(*r.film, x, y) - expected), 4.0 * r.film->y_standard_error(x, y))
          << x << "," << y << ": " << y_of(*r.film, x, y);
    }
}

// An emissive texture (2 x 1: code values 255 and 128) with emissiveFactor 1 and emissiveStrength S: each half
// of the quad, seen directly, has luminance S times its sRGB-decoded texel.
TEST(TexturedGltfRender, EmissiveTextureScalesTheEmittedLuminance) {
  ScratchDirectory dir;
  GltfBuilder g;
  add_quad(g);
  const auto png = grey_png(dir, 2, 1, {255, 128});
  g.doc["images"] = nlohmann::json::array({{{"uri", "data:image/png;base64," + test::base64(png)}}});  // a data URI
  g.doc["samplers"] = nlohmann::json::array({{{"magFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33071}}});
  g.doc["textures"] = nlohmann::json::array({{{"source", 0}, {"sampler", 0}}});
  const double strength = 50.0;
  g.doc["materials"] = nlohmann::json::array(
      {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.0, 0.0, 0.0, 1.0}}, {"metallicFactor", 0.0}}},
        {"emissiveFactor", {1.0, 1.0, 1.0}},
        {"emissiveTexture", {{"index", 0}}},
        {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", strength}}}}}}});
  GltfBuilder::write(dir / "emissive.gltf", g.gltf_text());
  const int n = 4;
  const Rendered r = render(dir, "emissive.gltf", "[]", n, 32, 1);
  const double left = strength * 1.0, right = strength * srgb_to_linear(128.0 / 255.0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double expected = x < n / 2 ? left : right;
      EXPECT_LT(std::abs(y_of(*r.film, x, y) - expected), 4.0 * r.film->y_standard_error(x, y))
          << x << "," << y << ": " << y_of(*r.film, x, y) << " +- " << r.film->y_standard_error(x, y);
    }
  const CellMean a = cell_mean(*r.film, n, [&](int x, int) { return x < n / 2; });
  const CellMean b = cell_mean(*r.film, n, [&](int x, int) { return x >= n / 2; });
  const double ratio = a.mean / b.mean, sigma = ratio * std::hypot(a.sigma / a.mean, b.sigma / b.mean);
  EXPECT_LT(std::abs(ratio - left / right), 4.0 * sigma) << ratio << " +- " << sigma;
  // The light's luminous flux is the area mean: pi * area * mean luminance (one side).
  ASSERT_EQ(r.scene->lights().size(), 1u);
  const double flux = r.scene->lights()[0]->luminous_flux().value;
  EXPECT_NEAR(flux / (std::numbers::pi * 4.0 * 0.5 * (left + right)), 1.0, 2e-3);  // 64 x 64 strata
}

}  // namespace
}  // namespace candela
