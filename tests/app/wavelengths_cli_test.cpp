// The wavelength strategy through the command line: --wavelengths on measure and render, the scene key
// render.wavelengths, and what the run record, the EXR attributes and `candela info` say about it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "imaging/exr_reader.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("candela_wavelengths_cli_" + name);
  fs::create_directories(dir);
  return dir;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

const std::string kSodium = std::string(CANDELA_SOURCE_DIR) + "/scenes/analytic/sodium-floor.json";

// The shipped sodium scene: adaptive by default, visible on request; the run record says which, and the adaptive
// error bar at the same sample count is far smaller (measured: 0.3 % vs 16 % at 1024 samples, seed 3).
TEST(WavelengthsCli, MeasureRecordsTheStrategyAndAdaptiveConverges) {
  const fs::path dir = scratch("measure");
  double rel[2] = {0, 0};
  int i = 0;
  for (const char* w : {"", "visible"}) {
    const fs::path json = dir / (std::string("out") + w + ".json");
    const std::string option = *w ? std::string(" --wavelengths ") + w : "";
    const auto r = test::run_candela("measure " + kSodium + " --samples 1024 --seed 3" + option + " --json " + json.string(), true);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const auto j = read_json(json);
    const auto& p = j["run"]["integrator"]["parameters"];
    EXPECT_EQ(p["wavelengths"], *w ? w : "adaptive") << p.dump();
    if (!*w) {
      EXPECT_DOUBLE_EQ(p["wavelengths_visible_share"].get<double>(), 0.2);
    }
    const auto& probe = j["probes"][0];
    rel[i++] = probe["std_error"].get<double>() / probe["value"].get<double>();
  }
  EXPECT_LT(rel[0], 0.01);
  EXPECT_GT(rel[1], 10.0 * rel[0]);
}

TEST(WavelengthsCli, RenderWritesTheStrategyToTheExr) {
  const fs::path dir = scratch("render");
  const std::string cornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const fs::path a = dir / "a.exr", u = dir / "u.exr", c = dir / "c.exr";
  ASSERT_EQ(test::run_candela("render " + kSodium + " --resolution 4x4 --spp 2 -o " + a.string()).exit_code, 0);
  ASSERT_EQ(test::run_candela("render " + kSodium + " --resolution 4x4 --spp 2 --wavelengths uniform -o " + u.string()).exit_code, 0);
  EXPECT_EQ(read_exr_channels(a).attributes.at("candela.integrator.wavelengths"), "adaptive");
  EXPECT_EQ(read_exr_channels(a).attributes.at("candela.integrator.wavelengths_visible_share"), "0.2");
  EXPECT_EQ(read_exr_channels(u).attributes.at("candela.integrator.wavelengths"), "uniform");
  // The Cornell box's broadband lamp: adaptive asked for, the lobe kept (it estimates the lamp's luminance better).
  ASSERT_EQ(test::run_candela("render " + cornell + " --resolution 4x4 --spp 2 -o " + c.string()).exit_code, 0);
  EXPECT_EQ(read_exr_channels(c).attributes.at("candela.integrator.wavelengths"),
            "visible (adaptive asked for; `candela info` says why)");
}

TEST(WavelengthsCli, InfoDescribesTheDistribution) {
  const auto r = test::run_candela("info " + kSodium + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto& w = j["wavelengths"];
  EXPECT_EQ(w["strategy"], "adaptive");
  EXPECT_DOUBLE_EQ(w["visible_share"].get<double>(), 0.2);
  ASSERT_EQ(w["light_shares"].size(), 1u);
  EXPECT_DOUBLE_EQ(w["light_shares"][0].get<double>(), 1.0);
  EXPECT_GT(w["bins"].get<int>(), 470);
  const auto text = test::run_candela("info " + kSodium);
  EXPECT_NE(text.out.find("wavelength distribution adaptive: 80 %"), std::string::npos) << text.out;
}

TEST(WavelengthsCli, BadStrategyExitsTwoNamingTheKey) {
  const fs::path dir = scratch("bad");
  std::ifstream in(kSodium);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = R"("wavelengths": "adaptive")";
  text.replace(text.find(from), from.size(), R"("wavelengths": "hero")");
  const fs::path scene = dir / "bad.json";
  std::ofstream(scene) << text;
  const auto r = test::run_candela("measure " + scene.string() + " --samples 4", true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("render.wavelengths"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("adaptive, visible or uniform"), std::string::npos) << r.out;
  const auto o = test::run_candela("measure " + kSodium + " --samples 4 --wavelengths hero", true);
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.out.find("--wavelengths"), std::string::npos) << o.out;
}

}  // namespace
}  // namespace candela
