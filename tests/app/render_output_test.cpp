#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "imaging/exr_reader.h"
#include "imaging/png_reader.h"
#include "photometry/photometric_constants.h"
#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// `candela render` writes a 32-bit float EXR with absolute XYZ, RGB and
// spectral channels whose integral against y-bar K_m is the Y channel.
TEST(RenderOutput, ExrChannelsAttributesAndSpectralConsistency) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_render_output";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", exr = dir / "out.exr", png = dir / "out.png";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "resolution": [8, 6]},
    "render": {"spp": 64, "seed": 3},
    "materials": {"w": {"type": "lambert", "reflectance": {"rgb": [0.8, 0.4, 0.2]}}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "w"}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })";
  const auto r = test::run_candela("render " + scene.string() + " -o " + exr.string() +
                                       " --spectral 360:830:5 --preview " + png.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_TRUE(fs::exists(png));
  const ExrChannels e = read_exr_channels(exr);
  EXPECT_EQ(e.width, 8);
  EXPECT_EQ(e.height, 6);
  for (const char* c : {"X", "Y", "Z", "R", "G", "B", "S0.362,500000nm", "S0.552,500000nm", "S0.827,500000nm"}) {
    ASSERT_TRUE(e.channels.count(c)) << c;
    EXPECT_EQ(e.pixel_types.at(c), "FLOAT") << c;
  }
  EXPECT_EQ(e.attributes.at("candela.samplesPerPixel"), "64");
  EXPECT_EQ(e.attributes.at("candela.integrator"), "path");
  EXPECT_EQ(e.attributes.at("candela.seed"), "3");
  EXPECT_EQ(e.attributes.at("candela.sceneFile"), scene.string());
  EXPECT_TRUE(e.attributes.count("candela.renderTimeSeconds"));
  EXPECT_TRUE(e.attributes.count("candela.units.XYZ"));
  EXPECT_TRUE(e.attributes.count("candela.units.spectral"));

  // Background pixels see the environment: Y = 100 cd/m2 exactly in expectation.
  const auto& y = e.channels.at("Y");
  EXPECT_NEAR(y[0], 100.0f, 3.0f);
  // Every pixel: sum over bins of S_b * K_m * integral of y-bar over the bin equals Y within 1 %.
  // (Exact for the estimator up to the variation of the radiance inside a 5 nm bin.)
  std::vector<double> ybar_bin;
  for (int b = 0; b < 94; ++b) ybar_bin.push_back(integrate(cie_y_bar(), 360.0 + 5 * b, 365.0 + 5 * b));
  for (std::size_t p = 0; p < y.size(); ++p) {
    double sum = 0.0;
    for (int b = 0; b < 94; ++b) {
      char name[32];
      std::snprintf(name, sizeof name, "S0.%d,500000nm", 360 + 5 * b + 2);
      sum += e.channels.at(name)[p] * ybar_bin[static_cast<std::size_t>(b)];
    }
    EXPECT_NEAR(kKm * sum / y[p], 1.0, 0.01) << "pixel " << p;
  }
}

// The per-pixel error bars are calibrated: two renders with different seeds
// differ at each pixel by z = (Y1 - Y2) / sqrt(se1^2 + se2^2), which should
// be about standard normal, so about 95 % of the pixels have |z| < 2 (with 32
// samples per pixel the estimated errors make z slightly heavier-tailed).
// That holds for independent samples (--sampler independent-lattice). With the
// default owen-sobol sampler the samples of a pixel are stratified, so the
// error bar (computed as if they were independent) is conservative: the two
// renders differ by less, and more than 95 % of the pixels have |z| < 2.
void check_standard_error(const std::string& sampler, double min_fraction, double max_fraction) {
  const fs::path dir = fs::path(testing::TempDir()) / ("candela_render_stderr_" + sampler);  // one per test: they run in parallel
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0.5, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "resolution": [32, 32]},
    "render": {"spp": 32},
    "materials": {"w": {"type": "lambert", "reflectance": 0.7}, "g": {"type": "modified_phong", "kd": 0.3, "ks": 0.5, "exponent": 20}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "g"},
               {"type": "rectangle", "corner": [-3, -0.8, 3], "edge1": [6, 0, 0], "edge2": [0, 0, -6], "material": "w"}],
    "lights": [{"type": "point", "position": [1, 2, 1], "intensity": 100},
               {"type": "environment", "spectrum": "D65", "luminance": 10}]
  })";
  ExrChannels runs[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path exr = dir / ("seed" + std::to_string(i) + ".exr");
    const auto r = test::run_candela("render " + scene.string() + " -o " + exr.string() + " --seed " + std::to_string(i + 1) +
                                     " --sampler " + sampler, true);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("median relative standard error of Y"), std::string::npos) << r.out;
    runs[i] = read_exr_channels(exr);
    ASSERT_TRUE(runs[i].channels.count("stderr.Y"));
    EXPECT_TRUE(runs[i].attributes.count("candela.units.stderr"));
  }
  int within = 0, counted = 0;
  for (std::size_t p = 0; p < runs[0].channels.at("Y").size(); ++p) {
    const double s1 = runs[0].channels.at("stderr.Y")[p], s2 = runs[1].channels.at("stderr.Y")[p];
    const double s = std::sqrt(s1 * s1 + s2 * s2);
    if (!(s > 0.0)) continue;
    const double z = (runs[0].channels.at("Y")[p] - runs[1].channels.at("Y")[p]) / s;
    ++counted;
    within += std::abs(z) < 2.0;
  }
  ASSERT_GT(counted, 900);
  const double fraction = static_cast<double>(within) / counted;
  std::printf("%s: pixels with |z| < 2: %.4f of %d\n", sampler.c_str(), fraction, counted);
  EXPECT_GT(fraction, min_fraction) << sampler;
  EXPECT_LT(fraction, max_fraction) << sampler;
}

TEST(RenderOutput, StandardErrorChannelIsCalibrated) { check_standard_error("independent-lattice", 0.90, 0.985); }

TEST(RenderOutput, StandardErrorChannelIsConservativeForOwenSobol) { check_standard_error("owen-sobol", 0.95, 1.0001); }

// A render stopped by --time or by Ctrl-C (SIGINT) still writes a complete
// image of the samples computed so far.
TEST(RenderOutput, StoppedRendersKeepWhatWasComputed) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_render_stop";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "resolution": [32, 32]},
    "materials": {"w": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "w"}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })";
  const fs::path timed = dir / "timed.exr";
  fs::remove(timed);
  const auto t = test::run_candela("render " + scene.string() + " -o " + timed.string() + " --spp 10000000 --time 0.5", true);
  EXPECT_EQ(t.exit_code, 0) << t.out;
  EXPECT_NE(t.out.find("stopped early"), std::string::npos) << t.out;
  // The top row sees only the environment (the sphere subtends 15.5 degrees, the row is at 20):
  // its mean over 32 pixels is 100 cd/m2 within a few per cent even after a few tens of samples.
  const auto top_row_mean = [](const ExrChannels& e) {
    double sum = 0.0;
    for (int x = 0; x < 32; ++x) sum += e.channels.at("Y")[static_cast<std::size_t>(x)];
    return sum / 32.0;
  };
  const ExrChannels a = read_exr_channels(timed);
  EXPECT_NEAR(top_row_mean(a), 100.0, 3.0);
  // The file says what was traced: at least the first pass, fewer than asked.
  EXPECT_EQ(a.attributes.at("candela.stoppedEarly"), "true");
  EXPECT_EQ(a.attributes.at("candela.samplesRequested"), "10000000");
  const long spp = std::stol(a.attributes.at("candela.samplesPerPixel"));
  EXPECT_GE(spp, 1);
  EXPECT_LT(spp, 10000000);

  const fs::path interrupted = dir / "interrupted.exr";
  fs::remove(interrupted);  // so that the file checked below is this run's
  // --foreground: timeout then signals the render once. Without it, timeout also signals its own process group,
  // which holds the render: a second SIGINT that arrives after the first was handled means "exit now, without a
  // file" (stop_signals.h), and on a loaded machine the two do not always merge into one.
  // A luminance false-colour picture shows the stopped render's image, so it is written too (an illuminance one,
  // which takes samples of its own, is not: tests/app/false_colour_render_test.cpp).
  const fs::path picture = dir / "interrupted.png";
  fs::remove(picture);
  const std::string cmd = "timeout --foreground -s INT 1 " + test::candela_binary() + " render " + scene.string() + " -o " +
                          interrupted.string() + " --spp 10000000 --false-colour luminance " + picture.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[4096];
  std::string out;
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  EXPECT_NE(out.find("stopped early"), std::string::npos) << out;
  ASSERT_TRUE(fs::exists(interrupted)) << out;
  const ExrChannels b = read_exr_channels(interrupted);
  EXPECT_NEAR(top_row_mean(b), 100.0, 3.0);
  ASSERT_TRUE(fs::exists(picture)) << out;
  const PngContents png = read_png(picture);
  EXPECT_EQ(png.text.at("candela.falseColour.stoppedEarly"), "true");
  EXPECT_EQ(png.text.at("candela.falseColour.samplesPerPixel"), b.attributes.at("candela.samplesPerPixel"));
}

// --resolution overrides the scene's image size; a malformed value is an
// error naming the option, and nothing is written.
TEST(RenderOutput, ResolutionOverride) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_render_resolution";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", exr = dir / "out.exr";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "resolution": [32, 32]},
    "render": {"spp": 2},
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })";
  const auto r = test::run_candela("render " + scene.string() + " -o " + exr.string() + " --resolution 12x5", true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels e = read_exr_channels(exr);
  EXPECT_EQ(e.width, 12);
  EXPECT_EQ(e.height, 5);
  EXPECT_EQ(e.attributes.at("candela.stoppedEarly"), "false");
  EXPECT_EQ(e.attributes.at("candela.samplesPerPixel"), "2");
  for (const char* bad : {"12", "0x5", "12x-5", "12x5x3", "axb", "12 x 5"}) {
    const fs::path out = dir / "bad.exr";
    const auto b = test::run_candela("render " + scene.string() + " -o " + out.string() + " --resolution '" + bad + "'",
                                     true);
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.out;
    EXPECT_NE(b.out.find("--resolution"), std::string::npos) << b.out;
    EXPECT_FALSE(fs::exists(out)) << bad;
  }
}

// With one sample per pixel the error is unknown: stderr.Y is -1 (never 0,
// which would read as an exact pixel), the attribute says so, and the run
// prints no median error; with two samples every stderr.Y is a real value.
TEST(RenderOutput, OneSamplePerPixelMarksTheErrorUnknown) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_render_unknown_error";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", exr1 = dir / "one.exr", exr2 = dir / "two.exr";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "resolution": [6, 4]},
    "materials": {"w": {"type": "lambert", "reflectance": {"rgb": [0.8, 0.4, 0.2]}}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "w"}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })";
  const auto one = test::run_candela("render " + scene.string() + " --spp 1 -o " + exr1.string(), true);
  ASSERT_EQ(one.exit_code, 0) << one.out;
  EXPECT_NE(one.out.find("relative standard error of Y unknown"), std::string::npos) << one.out;
  EXPECT_EQ(one.out.find("median relative standard error"), std::string::npos) << one.out;
  const ExrChannels e1 = read_exr_channels(exr1);
  for (float v : e1.channels.at("stderr.Y")) ASSERT_EQ(v, -1.0f);
  EXPECT_NE(e1.attributes.at("candela.units.stderr").find("-1 where"), std::string::npos);
  EXPECT_NE(e1.attributes.at("candela.stderrMeaning").find("-1 where"), std::string::npos);

  const auto two = test::run_candela("render " + scene.string() + " --spp 2 -o " + exr2.string(), true);
  ASSERT_EQ(two.exit_code, 0) << two.out;
  EXPECT_NE(two.out.find("median relative standard error"), std::string::npos) << two.out;
  const ExrChannels e2 = read_exr_channels(exr2);  // named: a range-for over a temporary's member would dangle
  for (float v : e2.channels.at("stderr.Y")) ASSERT_GE(v, 0.0f);
}

}  // namespace
}  // namespace candela
