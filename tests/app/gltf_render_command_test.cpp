// `candela render` of glTF files: a glTF camera used by a scene file without a
// camera and by `candela render model.gltf` directly; the default camera and
// environment of a model with neither; and the errors for files and cameras
// that cannot be rendered.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>

#include "imaging/exr_reader.h"
#include "imaging/scratch_directory.h"
#include "scenes/gltf_camera_model.h"
#include "scenes/gltf_default_scene.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;
using test::GltfBuilder;
using test::ScratchDirectory;

struct Image {
  int width = 0, height = 0;
  std::vector<float> y, se;
  std::map<std::string, std::string> attributes;
  double at(int x, int row) const { return y[static_cast<std::size_t>(row * width + x)]; }
  double se_at(int x, int row) const { return se[static_cast<std::size_t>(row * width + x)]; }
};

Image read(const fs::path& exr) {
  const ExrChannels e = read_exr_channels(exr);
  return {e.width, e.height, e.channels.at("Y"), e.channels.at("stderr.Y"), e.attributes};
}

// The pixels of the axis-aligned rectangle [x0, x1] x [y0, y1] (in pixel units): 1 for pixels wholly inside, 0
// for pixels wholly outside, -1 for pixels it cuts.
int coverage(int x, int row, double x0, double x1, double y0, double y1) {
  if (x >= x0 && x + 1 <= x1 && row >= y0 && row + 1 <= y1) return 1;
  if (x + 1 <= x0 || x >= x1 || row + 1 <= y0 || row >= y1) return 0;
  return -1;
}

// The mean of Y over the pixels of one coverage class and its standard error (independent pixels).
struct Mean {
  double value = 0.0, sigma = 0.0;
  int pixels = 0;
};
Mean mean_over(const Image& im, int wanted, double x0, double x1, double y0, double y1) {
  Mean m;
  double variance = 0.0;
  for (int row = 0; row < im.height; ++row)
    for (int x = 0; x < im.width; ++x)
      if (coverage(x, row, x0, x1, y0, y1) == wanted) {
        m.value += im.at(x, row);
        variance += im.se_at(x, row) * im.se_at(x, row);
        ++m.pixels;
      }
  if (m.pixels > 0) {
    m.value /= m.pixels;
    m.sigma = std::sqrt(variance) / m.pixels;
  }
  return m;
}

// A grey (0.5) quad in the plane x = 0 facing +X, y in [-0.4, 0.6], z in [-0.9, 0.3], and cameras[0] "Front":
// yfov 2 atan(0.5), aspectRatio 1.5, on a node at (2, 0, 0) turned 90 degrees about +Y (looking along -X) under a
// parent at (1, 0, 0): in the world at (3, 0, 0).
GltfBuilder quad_and_camera() {
  GltfBuilder g;
  test::add_quad(g, {0.0f, -0.4f, 0.3f}, {0.0f, 0.0f, -1.2f}, {0.0f, 1.0f, 0.0f}, test::add_grey_material(g, 0.5));
  const int camera = test::add_perspective_camera(g, 2.0 * std::atan(0.5), 1.5, "Front");
  const auto r = test::rotation_about_y(std::numbers::pi / 2);
  const int child =
      g.add_node({{"camera", camera}, {"translation", {2.0, 0.0, 0.0}}, {"rotation", {r[0], r[1], r[2], r[3]}}}, false);
  g.add_node({{"translation", {1.0, 0.0, 0.0}}, {"children", {child}}}, true);
  return g;
}

// Where glTF puts the quad on a 48x32 image: the view matrix (the inverse of the camera node's world matrix, a
// turn of 90 degrees about +Y after the translation (3, 0, 0)) takes the world point (0, y, z) to (-z, y, -3); the
// perspective matrix of yfov = 2 atan(0.5) and aspect 1.5 to NDC (-z / (1.5 * 0.5 * 3), y / (0.5 * 3)); pixels from
// the top-left corner: x = (1 + ndc_x) * 24, y = (1 - ndc_y) * 16.
double pixel_x(double z) { return (1.0 - z / 2.25) * 24.0; }
double pixel_y(double y) { return (1.0 - y / 1.5) * 16.0; }

// Every pixel wholly on the quad is darker than 0.75 L and every pixel wholly off it brighter (the quad reflects
// 0.5 L, the background is L): a camera off by one pixel, mirrored, or with yfov read as horizontal or as a half
// angle fails. The quad's pixels also average to rho L = 0.5 L within 4 sigma.
void expect_quad_where_gltf_puts_it(const Image& im, double background, const std::string& what) {
  ASSERT_EQ(im.width, 48) << what;
  ASSERT_EQ(im.height, 32) << what;
  const double x0 = pixel_x(0.3), x1 = pixel_x(-0.9), y0 = pixel_y(0.6), y1 = pixel_y(-0.4);  // 20.8..33.6, 9.6..20.3
  int inside = 0, outside = 0;
  for (int row = 0; row < im.height; ++row)
    for (int x = 0; x < im.width; ++x) {
      const int c = coverage(x, row, x0, x1, y0, y1);
      if (c == 1) {
        ++inside;
        EXPECT_LT(im.at(x, row), 0.75 * background) << what << ": pixel " << x << "," << row << " should see the quad";
      } else if (c == 0) {
        ++outside;
        EXPECT_GT(im.at(x, row), 0.75 * background) << what << ": pixel " << x << "," << row << " should not";
      }
    }
  EXPECT_EQ(inside, 12 * 10) << what;  // columns 21..32, rows 10..19
  EXPECT_GT(outside, 1200) << what;
  const Mean quad = mean_over(im, 1, x0, x1, y0, y1);
  EXPECT_LT(std::abs(quad.value - 0.5 * background), 4.0 * quad.sigma + 1e-6 * background)
      << what << ": " << quad.value << " +- " << quad.sigma;
  std::cout << "[ figures  ] " << what << ": quad " << quad.value << " +- " << quad.sigma << " cd/m2 for "
            << 0.5 * background << "\n";
}

TEST(GltfRenderCommand, GltfCameraFramesTheQuadFromSceneFileAndDirectly) {
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", quad_and_camera().gltf_text());
  // A scene file with no camera: the glTF's is used.
  GltfBuilder::write(dir / "scene.json", R"({"render": {"spp": 8},
    "shapes": [{"type": "gltf", "file": "model.gltf"}],
    "lights": [{"type": "environment", "luminance": 100}]})");
  const auto a = test::run_candela("render " + (dir / "scene.json").string() + " -o " + (dir / "a.exr").string() +
                                       " --resolution 48x32",
                                   true);
  ASSERT_EQ(a.exit_code, 0) << a.out;
  EXPECT_NE(a.out.find("camera from model.gltf cameras[0] \"Front\" (on nodes[1])"), std::string::npos) << a.out;
  const Image ia = read(dir / "a.exr");
  EXPECT_NE(ia.attributes.at("candela.gltfCamera").find("cameras[0] \"Front\""), std::string::npos);
  EXPECT_EQ(ia.attributes.count("candela.defaultEnvironment"), 0u);
  expect_quad_where_gltf_puts_it(ia, 100.0, "scene file");
  // The glTF alone: its camera, and the default environment (it has no light).
  const auto b = test::run_candela("render " + (dir / "model.gltf").string() + " -o " + (dir / "b.exr").string() +
                                       " --resolution 48x32 --spp 8",
                                   true);
  ASSERT_EQ(b.exit_code, 0) << b.out;
  const Image ib = read(dir / "b.exr");
  EXPECT_NE(ib.attributes.at("candela.gltfCamera").find("cameras[0] \"Front\""), std::string::npos);
  EXPECT_EQ(ib.attributes.count("candela.defaultCamera"), 0u);
  EXPECT_NE(ib.attributes.at("candela.defaultEnvironment").find("luminance 1000 cd/m2"), std::string::npos);
  expect_quad_where_gltf_puts_it(ib, kDefaultEnvironmentLuminance, "direct");
}

// An orthographic glTF camera (xmag 1.5, ymag 1, at (0.5, 0.5, 3) looking along -Z) over the unit quad in z = 0
// at 48x32: a view 3 m x 2 m, 1/16 m a pixel, so the quad covers exactly columns 16..31 and rows 8..23, at every
// depth (a perspective reading would shrink it with distance). Its pixels average rho L = 0.5 L within 4 sigma.
TEST(GltfRenderCommand, OrthographicGltfCameraPutsTheQuadOnItsPixels) {
  ScratchDirectory dir;
  GltfBuilder g;
  test::add_quad(g, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, test::add_grey_material(g, 0.5));
  g.doc["cameras"] = nlohmann::json::array({{{"type", "orthographic"}, {"name", "Plan"},
                                             {"orthographic", {{"xmag", 1.5}, {"ymag", 1.0}, {"znear", 0.0}, {"zfar", 9.0}}}}});
  g.add_node({{"camera", 0}, {"translation", {0.5, 0.5, 3.0}}}, true);
  GltfBuilder::write(dir / "plan.gltf", g.gltf_text());
  GltfBuilder::write(dir / "scene.json", R"({"render": {"spp": 8},
    "shapes": [{"type": "gltf", "file": "plan.gltf"}],
    "lights": [{"type": "environment", "luminance": 100}]})");
  const auto r = test::run_candela("render " + (dir / "scene.json").string() + " -o " + (dir / "o.exr").string() +
                                       " --resolution 48x32",
                                   true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Image im = read(dir / "o.exr");
  ASSERT_EQ(im.width, 48);
  EXPECT_NE(im.attributes.at("candela.gltfCamera").find("orthographic, a view 2 ymag = 2 m high"), std::string::npos);
  int inside = 0, wrong = 0;
  for (int row = 0; row < im.height; ++row)
    for (int x = 0; x < im.width; ++x) {
      const bool on_quad = x >= 16 && x < 32 && row >= 8 && row < 24;
      const bool dark = im.at(x, row) < 75.0;
      inside += on_quad && dark;
      wrong += on_quad != dark;
    }
  EXPECT_EQ(inside, 256);
  EXPECT_EQ(wrong, 0);
  const Mean quad = mean_over(im, 1, 16, 32, 8, 24);
  EXPECT_EQ(quad.pixels, 256);
  EXPECT_LT(std::abs(quad.value - 50.0), 4.0 * quad.sigma + 1e-4) << quad.value << " +- " << quad.sigma;
  std::cout << "[ figures  ] orthographic: quad " << quad.value << " +- " << quad.sigma << " cd/m2 for 50\n";
  // znear is a clipping plane: at 3.5 m (the quad is 3 m away) the quad is cut away and every pixel sees the sky.
  g.doc["cameras"][0]["orthographic"]["znear"] = 3.5;
  GltfBuilder::write(dir / "plan.gltf", g.gltf_text());
  const auto c = test::run_candela("render " + (dir / "scene.json").string() + " -o " + (dir / "c.exr").string() +
                                       " --resolution 48x32",
                                   true);
  ASSERT_EQ(c.exit_code, 0) << c.out;
  const Image clipped = read(dir / "c.exr");
  int sky = 0;
  for (int row = 0; row < clipped.height; ++row)
    for (int x = 0; x < clipped.width; ++x) sky += clipped.at(x, row) > 75.0;  // the quad's pixels were 50
  EXPECT_EQ(sky, 48 * 32) << c.out;
}

// The position a stated default camera gives ("position (x, y, z)").
glm::dvec3 stated_position(const std::string& text) {
  const std::regex number_triple(R"(position \(([-0-9.e+]+), ([-0-9.e+]+), ([-0-9.e+]+)\))");
  std::smatch m;
  if (!std::regex_search(text, m, number_triple)) return glm::dvec3(NAN);
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

// A box off the origin, no camera, no light, as .glb: the default camera and environment are stated on stderr and
// in the EXR, the box is at the image centre, and all of it projects inside the image and nothing outside its
// projection is dark.
TEST(GltfRenderCommand, GlbWithoutCameraOrLightGetsStatedDefaultsAndIsInView) {
  ScratchDirectory dir;
  GltfBuilder g;
  const glm::dvec3 lo{2.0, -1.0, -3.0}, hi{5.0, 0.5, -2.0};
  test::add_box(g, glm::vec3(lo), glm::vec3(hi), test::add_grey_material(g, 0.5));
  GltfBuilder::write(dir / "box.glb", g.glb_bytes());
  const fs::path exr = dir / "box.exr";
  const auto r = test::run_candela("render " + (dir / "box.glb").string() + " -o " + exr.string() +
                                       " --resolution 40x30 --spp 4",
                                   true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Image im = read(exr);
  ASSERT_TRUE(im.attributes.count("candela.defaultCamera"));
  ASSERT_TRUE(im.attributes.count("candela.defaultEnvironment"));
  const std::string camera = im.attributes.at("candela.defaultCamera");
  const std::string environment = im.attributes.at("candela.defaultEnvironment");
  EXPECT_NE(r.out.find("candela render: " + camera), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("candela render: " + environment), std::string::npos) << r.out;
  EXPECT_NE(camera.find("looking along -Z at (3.5, -0.25, -2.5)"), std::string::npos) << camera;
  EXPECT_NE(camera.find("vertical field of view 45 degrees, 40x30"), std::string::npos) << camera;
  EXPECT_NE(environment.find("uniform, CIE D65, luminance 1000 cd/m2"), std::string::npos) << environment;
  // The stated camera, projecting with a pinhole of its own here: look along -Z, +Y up, vertical 45 degrees.
  const glm::dvec3 eye = stated_position(camera);
  ASSERT_TRUE(std::isfinite(eye.x)) << camera;
  const double t = std::tan(22.5 * std::numbers::pi / 180.0), aspect = 40.0 / 30.0;
  double px0 = 1e9, px1 = -1e9, py0 = 1e9, py1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 p(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
    const glm::dvec3 v = p - eye;
    ASSERT_LT(v.z, 0.0);
    const double px = (1.0 + v.x / (-v.z * t * aspect)) * 20.0, py = (1.0 - v.y / (-v.z * t)) * 15.0;
    EXPECT_GE(px, 0.0) << k;
    EXPECT_LE(px, 40.0) << k;
    EXPECT_GE(py, 0.0) << k;
    EXPECT_LE(py, 30.0) << k;
    px0 = std::min(px0, px), px1 = std::max(px1, px), py0 = std::min(py0, py), py1 = std::max(py1, py);
  }
  const double L = kDefaultEnvironmentLuminance;
  EXPECT_LT(im.at(20, 15), 0.6 * L) << "the centre sees the box (0.5 L)";
  int dark = 0;
  for (int row = 0; row < im.height; ++row)
    for (int x = 0; x < im.width; ++x) {
      if (!(im.at(x, row) < 0.9 * L)) continue;
      ++dark;
      EXPECT_NE(coverage(x, row, px0, px1, py0, py1), 0) << "box light at " << x << "," << row << " outside its projection";
    }
  EXPECT_GT(dark, 100);
  EXPECT_NEAR(im.at(0, 0), L, 0.05 * L) << "a corner sees the environment";
  // `candela info` states the same defaults.
  const auto info = test::run_candela("info " + (dir / "box.glb").string(), true);
  EXPECT_EQ(info.exit_code, 0) << info.out;
  EXPECT_NE(info.out.find("candela info: default camera (the glTF has no camera)"), std::string::npos) << info.out;
}

// The default environment of luminance L over a Lambertian quad of reflectance rho with nothing else in the
// scene: every direction above the quad sees L, so its irradiance is pi L and its luminance rho L; the background
// is L. (Grey rho = 0.75 rather than white: white's rho L = L would match the background even if the quad were
// missed.)
TEST(GltfRenderCommand, DefaultEnvironmentOverLambertianQuadGivesRhoL) {
  ScratchDirectory dir;
  GltfBuilder g;
  const double rho = 0.75;
  test::add_quad(g, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, test::add_grey_material(g, rho));
  GltfBuilder::write(dir / "quad.glb", g.glb_bytes());
  const auto r = test::run_candela("render " + (dir / "quad.glb").string() + " -o " + (dir / "quad.exr").string() +
                                       " --resolution 16x16 --spp 64 --seed 5",
                                   true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const Image im = read(dir / "quad.exr");
  const double L = kDefaultEnvironmentLuminance;
  // The default camera: bounding sphere radius sqrt(2), distance sqrt(2) / sin(22.5 deg), looking at the quad's
  // centre: the quad's half width 1 is 1 / (d tan(22.5 deg)) in NDC.
  const double half = 22.5 * std::numbers::pi / 180.0;
  const double ndc = 1.0 / (std::sqrt(2.0) / std::sin(half) * std::tan(half));
  const double lo = (1.0 - ndc) * 8.0, hi = (1.0 + ndc) * 8.0;
  const Mean quad = mean_over(im, 1, lo, hi, lo, hi), background = mean_over(im, 0, lo, hi, lo, hi);
  EXPECT_GE(quad.pixels, 64);
  EXPECT_GE(background.pixels, 40);
  EXPECT_LT(std::abs(quad.value - rho * L), 4.0 * quad.sigma + 1e-6 * L) << quad.value << " +- " << quad.sigma;
  EXPECT_LT(std::abs(background.value - L), 4.0 * background.sigma + 1e-6 * L)
      << background.value << " +- " << background.sigma;
  std::cout << "[ figures  ] quad " << quad.value << " +- " << quad.sigma << " cd/m2 (" << quad.pixels
            << " pixels) for rho L = " << rho * L << "; background " << background.value << " +- " << background.sigma
            << " for L = " << L << "\n";
}

// Files that cannot be rendered: exit 2, one message naming the file (and the camera), nothing written.
TEST(GltfRenderCommand, BadFilesAndCamerasExitTwoNamingFileAndCamera) {
  ScratchDirectory dir;
  struct Case {
    std::string file, contents;
    std::vector<std::string> expected;
  };
  std::vector<Case> cases;
  {
    GltfBuilder g;
    g.add_floats({0, 0, 0}, "VEC3");
    g.add_node({{"camera", test::add_perspective_camera(g, 0.5, 0.0)}}, true);
    cases.push_back({"empty.glb", g.glb_bytes(), {"empty.glb: meshes: expected at least one triangle mesh"}});
  }
  const auto with_camera = [](nlohmann::json camera) {
    GltfBuilder g;
    test::add_quad(g, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, test::add_grey_material(g, 0.5));
    camera["name"] = "Cam";
    g.doc["cameras"] = nlohmann::json::array({camera});
    g.add_node({{"camera", 0}, {"translation", {0, 0, 3}}}, true);
    return g.gltf_text();
  };
  const nlohmann::json persp = {{"type", "perspective"}, {"perspective", {{"yfov", 0.0}, {"znear", 0.1}}}};
  nlohmann::json negative = persp, huge = persp;
  negative["perspective"]["yfov"] = -0.3;
  huge["perspective"]["yfov"] = 0.123456;  // replaced by 1e400 (beyond a double) in the text below
  std::string huge_text = with_camera(huge);
  huge_text.replace(huge_text.find("0.123456"), 8, "1e400");
  cases.push_back({"zero.gltf", with_camera(persp), {"zero.gltf: cameras[0] \"Cam\" (on nodes[1]): perspective.yfov", "got 0"}});
  cases.push_back({"negative.gltf", with_camera(negative), {"negative.gltf: cameras[0] \"Cam\"", "perspective.yfov", "got -0.3"}});
  // JSON cannot hold NaN or infinity; an overflowing yfov is refused by tinygltf's parser, naming the file (the
  // NaN check on the camera itself is in tests/scenes/gltf_camera_test.cpp).
  cases.push_back({"huge.gltf", huge_text, {"huge.gltf: not a valid glTF 2.0 JSON", "1e400"}});
  cases.push_back({"ortho.gltf",
                   with_camera({{"type", "orthographic"},
                                {"orthographic", {{"xmag", 2.0}, {"ymag", 0.0}, {"znear", 0.1}, {"zfar", 9.0}}}}),
                   {"ortho.gltf: cameras[0] \"Cam\" (on nodes[1]): orthographic.ymag", "got 0"}});
  for (const auto& k : cases) {
    GltfBuilder::write(dir / k.file, k.contents);
    const fs::path out = dir / (k.file + ".exr");
    const auto r = test::run_candela("render " + (dir / k.file).string() + " -o " + out.string(), true);
    EXPECT_EQ(r.exit_code, 2) << k.file << ": " << r.out;
    for (const auto& e : k.expected) EXPECT_NE(r.out.find(e), std::string::npos) << k.file << ": " << e << " in " << r.out;
    EXPECT_FALSE(fs::exists(out)) << out;
  }
  // The same bad camera chosen by a scene file: the scene file, its key and the glTF file.
  GltfBuilder::write(dir / "scene.json", R"({"camera": {"gltf": "Cam"}, "shapes": [{"type": "gltf", "file": "zero.gltf"}]})");
  const auto s = test::run_candela("render " + (dir / "scene.json").string() + " -o " + (dir / "s.exr").string(), true);
  EXPECT_EQ(s.exit_code, 2) << s.out;
  EXPECT_NE(s.out.find((dir / "scene.json").string() + ": shapes[0].file: " + (dir / "zero.gltf").string() +
                       ": cameras[0] \"Cam\" (on nodes[1]): perspective.yfov"),
            std::string::npos)
      << s.out;
  EXPECT_FALSE(fs::exists(dir / "s.exr"));
  // measure needs probes, which a glTF file cannot hold.
  const auto m = test::run_candela("measure " + (dir / "zero.gltf").string(), true);
  EXPECT_EQ(m.exit_code, 2) << m.out;
  EXPECT_NE(m.out.find("zero.gltf: probes: a glTF file has no probes"), std::string::npos) << m.out;
}

}  // namespace
}  // namespace candela
