#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

TEST(InfoCommand, ReportsLuminousFluxAndWhatIsBuilt) {
  const fs::path scene = fs::path(testing::TempDir()) / "candela_info_scene.json";
  std::ofstream(scene) << R"({
    "materials": {"w": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [0, 2, 0], "edge1": [1, 0, 0], "edge2": [0, 0, 2], "material": "w",
                "emission": {"spectrum": {"blackbody": 3000}, "luminance": 1000}},
               {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "w"}],
    "lights": [{"type": "point", "position": [0, 1, 0], "spectrum": "A", "intensity": 1000}]
  })";
  const auto r = test::run_candela("info " + scene.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["lights"].size(), 2u);
  // Emitting rectangle: pi L A; point light: 4 pi I.
  EXPECT_NEAR(j["lights"][0]["luminous_flux_lm"].get<double>(), std::numbers::pi * 1000.0 * 2.0, 1e-6);
  EXPECT_NEAR(j["lights"][1]["luminous_flux_lm"].get<double>(), 4.0 * std::numbers::pi * 1000.0, 1e-6);
  EXPECT_FALSE(j["has_specular_surfaces"].get<bool>());
  EXPECT_TRUE(j["camera"].is_null());
  bool skips_image = false;
  for (const auto& s : j["skips"]) skips_image |= s.get<std::string>().find("image") != std::string::npos;
  EXPECT_TRUE(skips_image);
  EXPECT_EQ(test::run_candela("info /nonexistent.json").exit_code, 2);
}

// The camera as read: its projection, field of view or view height, and clipping planes, in the JSON and in the
// "builds" line of the film.
TEST(InfoCommand, ReportsTheCameraProjectionAndClipping) {
  const fs::path scene = fs::path(testing::TempDir()) / "candela_info_camera.json";
  std::ofstream(scene) << R"({
    "camera": {"projection": "orthographic", "view_height": 3.5, "position": [0, 4, 0], "look_at": [0, 0, 0],
               "up": [0, 0, -1], "near": 1.25, "resolution": [70, 50]},
    "lights": [{"type": "point", "position": [0, 1, 0], "spectrum": "A", "intensity": 10}]
  })";
  const auto r = test::run_candela("info " + scene.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["camera"]["projection"], "orthographic");
  EXPECT_EQ(j["camera"]["view_height_m"].get<double>(), 3.5);
  EXPECT_EQ(j["camera"]["near_m"].get<double>(), 1.25);
  EXPECT_TRUE(j["camera"]["far_m"].is_null());
  bool stated = false;
  for (const auto& b : j["builds"])
    stated |= b.get<std::string>() ==
              "film 70x50, orthographic camera, a view 3.5 m high, clipped to 1.25 .. infinity m along the view";
  EXPECT_TRUE(stated) << j["builds"].dump();
}

}  // namespace
}  // namespace candela
