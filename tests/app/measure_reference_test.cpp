#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// The photon integrator on the mirror-image case (exact 51.5423 lx in the file's "reference"): measure states the
// reference and the deviation in standard errors, in the table and the JSON, and it is within 4 sigma plus the known
// kernel bias (below 2e-4 relative, tests/integrators/photon_integrator_test.cpp).
TEST(MeasureReference, AnalyticSceneDeviationWithinFourSigma) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_measure_reference";
  fs::create_directories(dir);
  const fs::path json = dir / "out.json";
  const auto r = test::run_candela("measure " + std::string(CANDELA_SOURCE_DIR) +
                                   "/scenes/analytic/spot-in-mirror.json --integrator photon --caustic-photons 100000 --samples 12 --seed 3 --json " +
                                   json.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("reference 51.5423 lx (exact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("deviation"), std::string::npos) << r.out;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  const auto& p = j["probes"][0];
  ASSERT_TRUE(p.contains("reference")) << p.dump();
  EXPECT_DOUBLE_EQ(p["reference"].get<double>(), 51.5423);
  EXPECT_FALSE(p["reference_source"].get<std::string>().empty());
  ASSERT_TRUE(p["deviation_sigma"].is_number()) << p.dump();
  const double value = p["value"].get<double>(), se = p["std_error"].get<double>();
  EXPECT_NEAR(p["deviation_sigma"].get<double>(), (value - 51.5423) / se, 1e-9);
  EXPECT_LT(std::abs(value - 51.5423), 4.0 * se + 2e-4 * 51.5423) << value << " +- " << se;
  EXPECT_LT(se, 0.05 * 51.5423);  // the test can fail: the error bar is tight enough to mean something
}

// A probe without a reference has no deviation fields; a bad reference is exit 2 naming the file and the key.
TEST(MeasureReference, BadReferenceIsExitTwoNamingTheKey) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_measure_bad_reference";
  fs::create_directories(dir);
  for (const std::string value : {"-1", "NaN", "1e999", "\"51\""}) {
    const fs::path scene = dir / "scene.json";
    std::ofstream(scene) << R"({"lights": [{"type": "point", "position": [0, 1, 0], "spectrum": "D65", "intensity": 1}],
      "probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0], "reference": )"
                         << value << "}]}";
    const auto r = test::run_candela("measure " + scene.string() + " --samples 64", true);
    EXPECT_EQ(r.exit_code, 2) << value << ": " << r.out;
    EXPECT_NE(r.out.find(scene.string()), std::string::npos) << value << ": " << r.out;
    // NaN is not JSON at all (the parser's message names the line); the others name the key (1e999 with its
    // line and column too).
    if (value != "NaN") {
      EXPECT_NE(r.out.find("probes[0].reference: expected"), std::string::npos) << value << ": " << r.out;
    }
  }
}

}  // namespace
}  // namespace candela
