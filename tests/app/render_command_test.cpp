#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// Each malformed scene gives a message naming the file and the key (or line), exit code 2, no output.
TEST(RenderCommand, BadScenesFailCleanly) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_bad_scenes";
  fs::create_directories(dir);
  const std::string cam = R"("camera": {"resolution": [4, 4]}, )";
  const std::string mat = R"("materials": {"w": {"type": "lambert", "reflectance": 0.5}}, )";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{ \"camera\": ", "syntax error"},
      {"{" + cam + R"("shapez": []})", "shapez"},
      {"{" + cam + R"("shapes": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "nope"}]})", "shapes[0].material"},
      {"{" + cam + mat + R"("shapes": [{"type": "sphere", "center": [0,0,0], "radius": -1, "material": "w"}]})", "shapes[0].radius"},
      {"{" + cam + mat + R"("shapes": [{"type": "sphere", "center": [0,0,"NaN"], "radius": 1, "material": "w"}]})", "shapes[0].center[2]"},
      {"{" + cam + mat + R"("shapes": [{"type": "rectangle", "corner": [0,0,0], "edge1": [1,0,0], "edge2": [2,0,0], "material": "w"}]})", "shapes[0]"},
      {"{" + cam + mat + R"("shapes": [{"type": "torus", "material": "w"}]})", "shapes[0].type"},
      {"{" + cam + R"("materials": {"w": {"type": "lambert", "reflectance": 1.5}}})", "materials.w.reflectance"},
      {"{" + cam + R"("lights": [{"type": "point", "position": [0,1,0], "intensity": -5}]})", "lights[0].intensity"},
      {"{" + cam + R"("lights": [{"type": "point", "position": [0,1,0], "intensity": 5, "flux": 3}]})", "lights[0]"},
      {"{" + cam + R"("lights": [{"type": "environment", "spectrum": "D66", "luminance": 1}]})", "lights[0].spectrum"},
      {R"({"camera": {"fov": 0}})", "camera.fov"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path scene = dir / ("bad" + std::to_string(i) + ".json");
    const fs::path out = dir / ("bad" + std::to_string(i) + ".exr");
    std::ofstream(scene) << cases[i].first;
    const auto r = test::run_candela("render " + scene.string() + " -o " + out.string(), true);
    EXPECT_EQ(r.exit_code, 2) << cases[i].first << "\n" << r.out;
    EXPECT_NE(r.out.find(scene.string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(cases[i].second), std::string::npos) << "expected '" << cases[i].second << "' in: " << r.out;
    EXPECT_FALSE(fs::exists(out)) << out;
  }
  const auto missing = test::run_candela("render " + (dir / "missing.json").string() + " -o " + (dir / "m.exr").string(), true);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("missing.json"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace candela
