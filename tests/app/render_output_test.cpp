#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "imaging/exr_reader.h"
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

}  // namespace
}  // namespace candela
