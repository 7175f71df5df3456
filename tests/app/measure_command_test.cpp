#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

TEST(MeasureCommand, WritesJsonCsvAndFalseColour) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_measure";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << R"({
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "desk", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0], "scotopic": true},
               {"name": "plane", "type": "illuminance_grid", "corner": [-1, 0, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2],
                "counts": [3, 2], "normal": [0, 1, 0]}]
  })";
  const fs::path json = dir / "out.json", csv = dir / "out.csv", png = dir / "grid.png";
  const auto r = test::run_candela("measure " + scene.string() + " --samples 2048 --json " + json.string() + " --csv " +
                                   csv.string() + " --false-colour " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("desk"), std::string::npos);
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["probes"].size(), 2u);
  const auto& desk = j["probes"][0];
  for (const char* k : {"name", "quantity", "unit", "value", "std_error", "ci95", "samples", "time_s"})
    EXPECT_TRUE(desk.contains(k)) << k;
  EXPECT_EQ(desk["unit"], "lx");
  EXPECT_EQ(desk["samples"], 2048);
  EXPECT_NEAR(desk["value"].get<double>(), 250.0, 4 * desk["std_error"].get<double>() + 1e-9);
  EXPECT_TRUE(desk.contains("scotopic_value"));
  const auto& grid = j["probes"][1];
  EXPECT_EQ(grid["points"].size(), 6u);
  for (const char* k : {"min", "mean", "max", "uniformity_u0"}) EXPECT_TRUE(grid.contains(k)) << k;
  EXPECT_LE(grid["min"].get<double>(), grid["mean"].get<double>());
  EXPECT_NEAR(grid["uniformity_u0"].get<double>(), grid["min"].get<double>() / grid["mean"].get<double>(), 1e-12);
  for (const char* k : {"integrator", "seed", "total_time_s", "candela_version"}) EXPECT_TRUE(j["run"].contains(k)) << k;
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_TRUE(fs::exists(png));

  // Bad input: no probes, missing file.
  const fs::path none = dir / "none.json";
  std::ofstream(none) << R"({"lights": []})";
  EXPECT_EQ(test::run_candela("measure " + none.string()).exit_code, 2);
  EXPECT_EQ(test::run_candela("measure " + (dir / "missing.json").string()).exit_code, 2);
}

}  // namespace
}  // namespace candela
