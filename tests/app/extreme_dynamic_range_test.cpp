// `candela render` end to end on extreme figures: 1e-3 and 1e5 cd/m2 in one image read back from the EXR, and the
// firefly statistics it prints and stores (max / median and 99.9th percentile / median of pixel Y).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "imaging/exr_reader.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// Two emitters 8 decades apart side by side, each filling half the view (the camera on the line between them):
// columns 0-3 see 1e-3 cd/m2, columns 4-7 1e5 cd/m2. Every pixel's Y equals its emitter's luminance within 4 of its
// own standard errors (the stderr.Y channel: the only noise is the sampling of wavelengths) plus 1e-6 relative (the
// float channel). The writer stores 32-bit FLOAT channels: a HALF channel would hold neither (its largest value is
// 65504, and 1e-3 is subnormal there with 3 significant digits).
TEST(ExtremeDynamicRange, MilliAndHundredKiloCandelasSurviveInOneExr) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_extreme_dynamic_range";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", exr = dir / "out.exr";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 20, "resolution": [8, 4]},
    "render": {"spp": 64, "seed": 5},
    "shapes": [{"type": "rectangle", "corner": [-5, -5, 0], "edge1": [5, 0, 0], "edge2": [0, 10, 0],
                "emission": {"spectrum": "D65", "luminance": 0.001}},
               {"type": "rectangle", "corner": [0, -5, 0], "edge1": [5, 0, 0], "edge2": [0, 10, 0],
                "emission": {"spectrum": "D65", "luminance": 100000}}]
  })";
  const auto r = test::run_candela("render " + scene.string() + " -o " + exr.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels e = read_exr_channels(exr);
  ASSERT_EQ(e.width, 8);
  ASSERT_EQ(e.height, 4);
  EXPECT_EQ(e.pixel_types.at("Y"), "FLOAT");
  const auto& y = e.channels.at("Y");
  const auto& sigma = e.channels.at("stderr.Y");
  double worst = 0.0;
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < 8; ++x) {
      const std::size_t i = static_cast<std::size_t>(row) * 8 + x;
      const double exact = x < 4 ? 1e-3 : 1e5;
      ASSERT_TRUE(std::isfinite(y[i]));
      EXPECT_LT(std::abs(y[i] - exact), 4.0 * sigma[i] + 1e-6 * exact) << x << ", " << row << ": " << y[i];
      EXPECT_LT(sigma[i], 2e-2 * exact) << x << ", " << row;
      worst = std::max(worst, std::abs(y[i] - exact) / exact);
    }
  std::printf("[ figures  ] 1e-3 and 1e5 cd/m2: largest relative deviation %.3g; pixels (0, 0) %.6g, (7, 0) %.6g\n",
              worst, y[0], y[7]);
  // Half the pixels at each: the median is the mean of the middle two, (1e-3 + 1e5) / 2, so max / median ~ 2.
  const double ratio = std::stod(e.attributes.at("candela.fireflyMaxOverMedian"));
  EXPECT_NEAR(ratio, 2.0, 0.05);
  EXPECT_NE(r.out.find("firefly statistics: max / median Y"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// A black image (a camera seeing nothing): the median is 0, so the ratios are reported as not defined, never inf or
// NaN, in the EXR and on stderr.
TEST(ExtremeDynamicRange, FireflyRatiosOfABlackImageAreNotDefined) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_firefly_black";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", exr = dir / "out.exr";
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 20, "resolution": [4, 4]},
    "render": {"spp": 4},
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.5, "material": "grey"}]
  })";
  const auto r = test::run_candela("render " + scene.string() + " -o " + exr.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels e = read_exr_channels(exr);
  EXPECT_EQ(e.attributes.at("candela.fireflyMaxOverMedian"), "not defined (median luminance 0)");
  EXPECT_EQ(e.attributes.at("candela.fireflyP999OverMedian"), "not defined (median luminance 0)");
  EXPECT_NE(r.out.find("max / median Y not defined (median luminance 0)"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// The default Cornell box at 64x64, 16 spp, seed 1: the firefly statistics are bounded. Measured: max / median 276.3,
// p99.9 / median 275.3 (median Y 73.4 cd/m2; both are the ceiling light's own pixels, 20 268 cd/m2, which the camera
// sees); bounds 560, about 2x. A regression that adds fireflies brighter than twice the light (a bad pdf, a lost MIS
// weight: one sample in 16 above 32 times the light's luminance) fails it.
TEST(ExtremeDynamicRange, CornellBoxFireflyStatisticsAreBounded) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_firefly_cornell";
  fs::create_directories(dir);
  const fs::path exr = dir / "out.exr";
  const auto r = test::run_candela("render -o " + exr.string() + " --spp 16 --seed 1 --resolution 64x64", true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels e = read_exr_channels(exr);
  const double max_ratio = std::stod(e.attributes.at("candela.fireflyMaxOverMedian"));
  const double p999_ratio = std::stod(e.attributes.at("candela.fireflyP999OverMedian"));
  std::printf("[ figures  ] Cornell box 64x64 16 spp seed 1: max / median %.4g, p99.9 / median %.4g\n", max_ratio,
              p999_ratio);
  EXPECT_TRUE(std::isfinite(max_ratio) && std::isfinite(p999_ratio));
  EXPECT_GE(max_ratio, p999_ratio);
  EXPECT_GE(p999_ratio, 1.0);
  EXPECT_LT(max_ratio, 560.0);
  EXPECT_LT(p999_ratio, 560.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace candela
