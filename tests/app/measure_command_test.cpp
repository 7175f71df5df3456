#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// --convergence logs error against run time: a row per round with rising
// time and samples, a standard error that falls as 1 / sqrt(samples), ending
// at the reported estimate below the requested relative error.
TEST(MeasureCommand, ConvergenceLogShowsErrorAgainstTime) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_measure_convergence";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", log = dir / "conv.csv", json = dir / "out.json";
  std::ofstream(scene) << R"({
    "materials": {"w": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-2, 0, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "w"}],
    "lights": [{"type": "point", "position": [0.5, 2, 0], "spectrum": "D65", "intensity": 100}],
    "probes": [{"name": "down", "type": "illuminance", "position": [0, 0.5, 0], "normal": [0, -1, 0]}]
  })";
  const auto r = test::run_candela("measure " + scene.string() + " --rel-error 0.002 --seed 4 --convergence " +
                                   log.string() + " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,name,point,samples,value,std_error,rel_error");
  struct Row {
    double time, samples, value, se, rel;
  };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row w{};
    char name[64];
    int point = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%63[^,],%d,%lf,%lf,%lf,%lf", &w.time, name, &point, &w.samples, &w.value,
                          &w.se, &w.rel),
              7)
        << line;
    rows.push_back(w);
  }
  ASSERT_GE(rows.size(), 3u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GE(rows[i].time, rows[i - 1].time);
    EXPECT_GT(rows[i].samples, rows[i - 1].samples);
  }
  // se sqrt(n) estimates the per-sample standard deviation: the same at every round (within a factor 1.5).
  const double first = rows.front().se * std::sqrt(rows.front().samples), last = rows.back().se * std::sqrt(rows.back().samples);
  EXPECT_NEAR(last / first, 1.0, 0.5);
  EXPECT_LE(rows.back().rel, 0.002);
  std::ifstream jin(json);
  const auto j = nlohmann::json::parse(jin);
  EXPECT_NEAR(rows.back().value, j["probes"][0]["value"].get<double>(), 1e-6 * rows.back().value);
}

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
  const auto& integrator = j["run"]["integrator"];
  EXPECT_EQ(integrator["name"], "path");
  EXPECT_NEAR(integrator["parameters"]["roulette_threshold"].get<double>(), 0.1, 1e-7);  // the probes' default
  EXPECT_EQ(integrator["parameters"]["max_depth"].get<int>(), 16);
  EXPECT_TRUE(j["probes"][0]["warnings"].empty());
  EXPECT_EQ(j["probes"][0]["non_finite_samples"].get<std::uint64_t>(), 0u);
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_TRUE(fs::exists(png));

  // Bad input: no probes, missing file.
  const fs::path none = dir / "none.json";
  std::ofstream(none) << R"({"lights": []})";
  EXPECT_EQ(test::run_candela("measure " + none.string()).exit_code, 2);
  EXPECT_EQ(test::run_candela("measure " + (dir / "missing.json").string()).exit_code, 2);
}

// With one sample per point there is no error estimate: the table says "unknown" and the JSON has null, never 0.
TEST(MeasureCommand, OneSampleHasAnUnknownErrorNotZero) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_measure_one";
  fs::create_directories(dir);
  const fs::path scene = dir / "scene.json", json = dir / "out.json", csv = dir / "out.csv";
  std::ofstream(scene) << R"({
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "desk", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "plane", "type": "illuminance_grid", "corner": [-1, 0, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2],
                "counts": [2, 2], "normal": [0, 1, 0]}]
  })";
  const auto r = test::run_candela("measure " + scene.string() + " --samples 1 --json " + json.string() + " --csv " +
                                   csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("unknown"), std::string::npos) << r.out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  for (const auto& p : j["probes"]) {
    EXPECT_TRUE(p["std_error"].is_null()) << p["name"];
    EXPECT_TRUE(p["ci95"].is_null()) << p["name"];
    EXPECT_GT(p["value"].get<double>(), 0.0) << p["name"];
  }
  EXPECT_TRUE(fs::exists(csv));
}

}  // namespace
}  // namespace candela
