// `candela render --false-colour`: the PNG read back maps, through the legend's colour scale, to the luminance and
// illuminance the scene is known to have.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <sys/wait.h>
#include <fstream>
#include <glm/geometric.hpp>
#include <string>

#include "imaging/false_colour_view.h"
#include "imaging/lightness_colour_map.h"
#include "imaging/png_reader.h"
#include "imaging/scratch_directory.h"
#include "integrators/illuminance_image.h"
#include "scenes/scene_loader.h"
#include "support/run_command.h"

namespace candela {
namespace {

using test::run_candela;
using test::ScratchDirectory;
using Colour = std::array<std::uint8_t, 3>;

void write_file(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

// Two emitting rectangles seen face-on, 150 and 350 cd/m² (D65), in front of nothing.
constexpr const char* kTwoEmitters = R"({
  "shapes": [
    {"type": "rectangle", "corner": [-2.2, -1, 0], "edge1": [2, 0, 0], "edge2": [0, 2, 0],
     "emission": {"spectrum": "D65", "luminance": 150}},
    {"type": "rectangle", "corner": [0.2, -1, 0], "edge1": [2, 0, 0], "edge2": [0, 2, 0],
     "emission": {"spectrum": "D65", "luminance": 350}}],
  "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}
})";

// The value of a view pixel decoded through the colour scale; NaN for a colour not on it (an iso-line).
double decode(const Colour& c, const FalseColourRange& range) {
  static const LightnessColourMap map;
  const auto t = map.value_of(c);
  return t ? range.value_at(*t) : NAN;
}

TEST(app_FalseColourRender, LuminanceRegionsAndLegendReadBackFromThePng) {
  const ScratchDirectory dir;
  write_file(dir / "two.json", kTwoEmitters);
  const auto png = dir / "lum.png";
  const auto r = run_candela("render " + (dir / "two.json").string() + " -o " + (dir / "two.exr").string() +
                                 " --resolution 64x32 --spp 16 --seed 3 --false-colour luminance " + png.string() +
                                 " --false-colour-range 0:400 --false-colour-steps 4",
                             true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const PngContents got = read_png(png);
  const FalseColourRange range(FalseColourScale::linear, 0.0, 400.0, 4);
  const FalseColourLayout layout = false_colour_layout(64, 32, range, "cd/m²");
  ASSERT_EQ(got.image.width(), layout.width);
  ASSERT_EQ(got.image.height(), layout.height);
  EXPECT_EQ(got.text.at("candela.falseColour.unit"), "cd/m2");
  EXPECT_EQ(got.text.at("candela.falseColour.range"), "0:400");
  // The emitters span x in [-2.2, -0.2] and [0.2, 2.2] at 5 m, y in [-1, 1]: at 8.79 pixels per metre (16 pixels
  // for 5 tan 20 deg), pixel columns 12.7-30.2 and 33.8-51.3, rows 7.2-24.8. Pixels well inside each:
  const double quantisation = 400.0 / (LightnessColourMap::kEntries - 1.0) / 2.0;  // half an entry of the map
  for (const auto& [x0, x1, exact] : {std::tuple{15, 28, 150.0}, std::tuple{36, 49, 350.0}}) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int y = 9; y < 23; ++y)
      for (int x = x0; x < x1; ++x) {
        const double v = decode(got.image.pixel(x, y), range);
        ASSERT_FALSE(std::isnan(v)) << x << "," << y << " is not a colour of the scale";
        sum += v, sum2 += v * v, ++n;
      }
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean)), se = sd / std::sqrt(n - 1.0);
    EXPECT_LT(std::abs(mean - exact), 4.0 * se + quantisation) << "region at x " << x0 << ": mean " << mean;
    EXPECT_LT(sd, 0.1 * exact);  // and each pixel is near it, not just the mean
  }
  // Between and around the emitters: nothing, 0 cd/m².
  EXPECT_EQ(got.image.pixel(32, 16), LightnessColourMap().colour(0.0));
  // The legend: swatch pixels have the colour of their step's middle, labels are the steps' boundaries.
  const char* labels[] = {"0", "100", "200", "300", "400"};
  for (int k = 0; k <= 4; ++k) EXPECT_EQ(layout.labels[static_cast<std::size_t>(k)].text, labels[k]);
  for (const auto& s : layout.swatches) {
    const Colour c = got.image.pixel(s.x + s.width / 2, s.y + s.height / 2);
    EXPECT_NEAR(decode(c, range), 100.0 * s.step + 50.0, quantisation + 1e-9) << "step " << s.step;
    EXPECT_EQ(got.image.pixel(s.x, s.y), c);
    EXPECT_EQ(got.image.pixel(s.x + s.width - 1, s.y + s.height - 1), c);
  }
  // Each emitter's edge against the 0 background crosses the step boundaries 100 (and 200, 300): on a row through
  // the middle, the iso-line colour appears at the emitters' edges (within a pixel or two: the lines follow the
  // 3 x 3 mean) and nowhere inside them or on the background.
  int line_pixels = 0;
  for (int x = 0; x < 64; ++x) {
    if (got.image.pixel(x, 16) != kIsoLineColour) continue;
    ++line_pixels;
    EXPECT_TRUE((x >= 11 && x <= 14) || (x >= 28 && x <= 31) || (x >= 32 && x <= 35) || (x >= 49 && x <= 52)) << x;
  }
  EXPECT_GE(line_pixels, 4);
}

// A 10 m floor under a 1000 cd point light 2 m up, with an illuminance probe on the floor at (1, 0, 0).
constexpr const char* kLitFloor = R"({
  "render": {"max_depth": 3},
  "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
  "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"}],
  "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
  "camera": {"position": [0, 3, 6], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 70},
  "probes": [{"name": "spot", "type": "illuminance", "position": [1, 0, 0], "normal": [0, 1, 0]}]
})";

TEST(app_FalseColourRender, IlluminancePixelsAreIntensityTimesCosineOverDistanceSquared) {
  const ScratchDirectory dir;
  write_file(dir / "floor.json", kLitFloor);
  const auto png = dir / "lux.png";
  const auto r = run_candela("render " + (dir / "floor.json").string() + " -o " + (dir / "floor.exr").string() +
                                 " --resolution 40x30 --spp 8 --seed 11 --false-colour illuminance " + png.string() +
                                 " --false-colour-range 0:300 --false-colour-steps 6 --overlay-probes "
                                 "--overlay-probe-samples 64",
                             true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("1 of 1 probe points in view and not hidden (0 hidden"), std::string::npos) << r.out;
  const PngContents got = read_png(png);
  EXPECT_EQ(got.text.at("candela.falseColour.unit"), "lx");
  const FalseColourRange range(FalseColourScale::linear, 0.0, 300.0, 6);
  // The same estimate in-process (same seed, samples and camera: the command line's float buffer).
  const SceneDescription d = load_scene_file((dir / "floor.json").string());
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 40, 30);
  IlluminanceImageSettings is;
  is.samples = 8;
  is.seed = 11;
  is.tracer.max_depth = 3;
  const IlluminanceImage e = render_illuminance_image(*scene, camera, is);
  glm::vec2 probe_px;
  ASSERT_TRUE(camera.project(glm::vec3(1, 0, 0), probe_px));
  const int px = static_cast<int>(probe_px.x), py = static_cast<int>(probe_px.y);
  int checked = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      if (std::abs(x - px) <= 25 && std::abs(y - py) <= 5) continue;  // the probe's mark and label
      const CameraRay ray = camera.generate_ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      if (ray.direction.y >= 0.0f) continue;
      const glm::vec3 p = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
      if (std::abs(p.x) > 5 || std::abs(p.z) > 5) continue;
      const glm::vec3 to_light = glm::vec3(0, 2, 0) - p;
      const double dist = glm::length(to_light), exact = 1000.0 * to_light.y / dist / (dist * dist);
      const double v = decode(got.image.pixel(x, y), range);
      if (std::isnan(v)) {  // an iso-line: the pixel or a neighbour lies on another step
        EXPECT_EQ(got.image.pixel(x, y), kIsoLineColour);
        continue;
      }
      if (exact > 300.0) continue;  // clamped to the top of the range
      // The PNG holds the float buffer to the scale's quantisation; the buffer is the exact value within 4 sigma.
      EXPECT_NEAR(v, e.at(x, y), 300.0 / (LightnessColourMap::kEntries - 1.0) / 2.0 + 1e-9) << x << "," << y;
      EXPECT_LT(std::abs(e.at(x, y) - exact), 4.0 * e.error_at(x, y) + 1e-4 * exact) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 300);
  // The probe's mark at its projected position.
  EXPECT_EQ(got.image.pixel(px, py), kMarkColour);
  EXPECT_EQ(got.image.pixel(px + 4, py), kLegendBackground);
}

// Ctrl-C (SIGINT, sent when the command says the illuminance has started) while the illuminance picture is
// computed: the EXR is already written, the picture is written with the rounds computed so far (fewer samples than
// the render's, which the PNG and stderr state; its pixels are the in-process estimate with that many samples), and
// the exit code is 130. The render is stopped by --time first, so its traced samples per pixel (hundreds) are what
// the illuminance is asked for.
TEST(app_FalseColourRender, CtrlCDuringTheIlluminanceKeepsWhatWasComputed) {
  const ScratchDirectory dir;
  write_file(dir / "floor.json", kLitFloor);
  const auto png = dir / "lux.png", exr = dir / "floor.exr";
  const std::string cmd = "sh -c 'echo pid $$; exec " + test::candela_binary() + " render " +
                          (dir / "floor.json").string() + " -o " + exr.string() +
                          " --resolution 40x30 --spp 1000000 --time 0.3 --seed 11 --false-colour illuminance " +
                          png.string() + " --false-colour-range 0:300' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  std::string out;
  long pid = 0;
  bool signalled = false;
  while (std::fgets(buf, sizeof buf, p)) {
    const std::string line = buf;
    out += line;
    if (line.rfind("pid ", 0) == 0) pid = std::stol(line.substr(4));
    if (!signalled && pid > 0 && line.find("illuminance for the false-colour picture") != std::string::npos) {
      kill(static_cast<pid_t>(pid), SIGINT);
      signalled = true;
    }
  }
  const int status = pclose(p);
  ASSERT_TRUE(signalled) << out;
  EXPECT_EQ(WEXITSTATUS(status), 130) << out;
  EXPECT_TRUE(std::filesystem::exists(exr)) << out;
  ASSERT_TRUE(std::filesystem::exists(png)) << out;
  EXPECT_NE(out.find("illuminance stopped early"), std::string::npos) << out;
  const PngContents got = read_png(png);
  EXPECT_EQ(got.text.at("candela.falseColour.stoppedEarly"), "true");
  const int samples = std::stoi(got.text.at("candela.falseColour.samplesPerPixel"));
  const int requested = std::stoi(got.text.at("candela.falseColour.samplesRequested"));
  EXPECT_GE(samples, 1);
  EXPECT_LT(samples, requested) << out;
  // The picture shows the estimate of `samples` samples per pixel, to the scale's quantisation.
  const SceneDescription d = load_scene_file((dir / "floor.json").string());
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 40, 30);
  IlluminanceImageSettings is;
  is.samples = samples;
  is.seed = 11;
  is.tracer.max_depth = 3;
  const IlluminanceImage e = render_illuminance_image(*scene, camera, is);
  const FalseColourRange range(FalseColourScale::linear, 0.0, 300.0, 8);
  int checked = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const double v = decode(got.image.pixel(x, y), range);
      if (std::isnan(v) || std::isnan(e.at(x, y)) || e.at(x, y) > 300.0) continue;  // iso-line, no surface, clamped
      EXPECT_NEAR(v, e.at(x, y), 300.0 / (LightnessColourMap::kEntries - 1.0) / 2.0 + 1e-9) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 300);
}

// Two probes on the floor, one behind a wall standing between it and the camera: only the visible one is drawn
// (its cross at its projected pixel), the hidden one is counted, and its projected pixel shows the wall.
TEST(app_FalseColourRender, ProbesHiddenBehindSurfacesAreNotDrawn) {
  const ScratchDirectory dir;
  write_file(dir / "wall.json", R"({
    "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [
      {"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"},
      {"type": "rectangle", "corner": [0, 0, 2], "edge1": [2, 0, 0], "edge2": [0, 2, 0], "material": "floor"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "camera": {"position": [0, 3, 6], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 70},
    "probes": [{"name": "behind", "type": "illuminance", "position": [1, 0, 0], "normal": [0, 1, 0]},
               {"name": "seen", "type": "illuminance", "position": [-1, 0, 0], "normal": [0, 1, 0]}]
  })");
  const auto png = dir / "lux.png";
  const auto r = run_candela("render " + (dir / "wall.json").string() + " -o " + (dir / "wall.exr").string() +
                                 " --resolution 80x60 --spp 2 --false-colour illuminance " + png.string() +
                                 " --overlay-probes --overlay-probe-samples 16",
                             true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("1 of 2 probe points in view and not hidden (1 hidden behind surfaces"), std::string::npos)
      << r.out;
  const PngContents got = read_png(png);
  const SceneDescription d = load_scene_file((dir / "wall.json").string());
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 80, 60);
  glm::vec2 seen, behind;
  ASSERT_TRUE(camera.project(glm::vec3(-1, 0, 0), seen));
  ASSERT_TRUE(camera.project(glm::vec3(1, 0, 0), behind));
  EXPECT_EQ(got.image.pixel(static_cast<int>(seen.x), static_cast<int>(seen.y)), kMarkColour);
  EXPECT_NE(got.image.pixel(static_cast<int>(behind.x), static_cast<int>(behind.y)), kMarkColour);
}

TEST(app_FalseColourRender, BadOptionsExitWith2NamingTheOption) {
  for (const std::string bad : {"--false-colour radiance x.png", "--false-colour luminance x.png --false-colour-range 5",
                                "--false-colour luminance x.png --false-colour-range 10:1",
                                "--false-colour luminance x.png --false-colour-scale log --false-colour-range 0:10",
                                "--false-colour luminance x.png --false-colour-steps 0",
                                "--false-colour-range 0:10"}) {
    const auto r = run_candela("render --resolution 8x8 --spp 1 -o /nonexistent/x.exr " + bad, true);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("--false-colour"), std::string::npos) << bad << ": " << r.out;
  }
}

}  // namespace
}  // namespace candela
