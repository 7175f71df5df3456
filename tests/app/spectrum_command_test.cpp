#include <gtest/gtest.h>

#include <algorithm>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace candela {
namespace {

using test::run_candela;

nlohmann::json json_of(const std::string& args) {
  const auto r = run_candela("spectrum " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args;
  return nlohmann::json::parse(r.out);
}

TEST(SpectrumCommand, HelpAndVersion) {
  const auto help = run_candela("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("spectrum"), std::string::npos);
  const auto sub = run_candela("spectrum --help");
  EXPECT_EQ(sub.exit_code, 0);
  EXPECT_NE(sub.out.find("--radiance"), std::string::npos);
  const auto v = run_candela("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("candela "), std::string::npos);
}

TEST(SpectrumCommand, BlackbodyFacts) {
  const auto j = json_of("blackbody:2856");
  for (const char* key : {"x", "y", "cct_K", "efficacy_lm_per_W"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["x"].get<double>(), 0.4476, 3e-4);
  EXPECT_NEAR(j["y"].get<double>(), 0.4074, 3e-4);
  EXPECT_NEAR(j["cct_K"].get<double>(), 2856.0, 0.5);
  EXPECT_NEAR(j["efficacy_lm_per_W"].get<double>(), 16.45, 0.1);
}

TEST(SpectrumCommand, LuminanceFromRadiance) {
  // 1 W/(m2 sr) of a 6500 K blackbody (all wavelengths) is its efficacy in cd/m2.
  const auto j = json_of("blackbody:6500 --radiance 2");
  EXPECT_NEAR(j["luminance_cd_per_m2"].get<double>(), 2.0 * j["efficacy_lm_per_W"].get<double>(), 1e-9);
  // A narrow line at 555 nm: 1 W/(m2 sr) is 683 cd/m2.
  const auto l = json_of("line:555:0.0001 --radiance 1");
  EXPECT_NEAR(l["luminance_cd_per_m2"].get<double>(), 683.0, 1e-3);
}

TEST(SpectrumCommand, IlluminantsAndFiles) {
  const auto d65 = json_of("illuminant:D65");
  EXPECT_NEAR(d65["x"].get<double>(), 0.3127, 2e-4);
  EXPECT_NEAR(d65["cct_K"].get<double>(), 6504.0, 5.0);
  const auto e = json_of("constant:1");
  EXPECT_NEAR(e["x"].get<double>(), 1.0 / 3.0, 2e-4);

  const std::string path = testing::TempDir() + "candela_spectrum_test.csv";
  {
    std::ofstream f(path);
    f << "nm,value\n380,1\n780,1\n";
  }
  const auto f = json_of("file:" + path);
  // Flat over 380-780: the equal-energy efficacy over that range.
  EXPECT_NEAR(f["efficacy_lm_per_W"].get<double>(), 683.0 * 106.857 / 400.0, 0.1);
  std::remove(path.c_str());
}

TEST(SpectrumCommand, BadSpecsExitWith2AndOneLine) {
  for (const char* bad : {"blackbody:-5", "blackbody:abc", "illuminant:D66", "line:", "line:555:0", "constant:-1",
                          "file:/nonexistent/x.csv", "nonsense", "foo:1"}) {
    const auto r = run_candela(std::string("spectrum ") + bad, true);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("candela spectrum:"), std::string::npos) << r.out;
  }
  EXPECT_EQ(run_candela("spectrum blackbody:3000 --radiance -1").exit_code, 2);
  EXPECT_EQ(run_candela("no-such-command").exit_code, 2);
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// A spectrum with no radiation inside the colour-matching functions' range has no chromaticity: it is reported
// as undefined (null in JSON), never as (0, 0), while its efficacy is exactly 0.
TEST(SpectrumCommand, InvisibleSpectrumHasUndefinedChromaticity) {
  for (const char* spec : {"line:300", "line:1e30"}) {
    const auto j = json_of(spec);
    EXPECT_TRUE(j["x"].is_null()) << spec << ": " << j.dump();
    EXPECT_TRUE(j["y"].is_null()) << spec;
    EXPECT_TRUE(j["cct_K"].is_null()) << spec;
    EXPECT_EQ(j["efficacy_lm_per_W"].get<double>(), 0.0) << spec;
    const auto text = run_candela(std::string("spectrum ") + spec);
    EXPECT_EQ(text.exit_code, 0);
    EXPECT_NE(text.out.find("chromaticity x, y   undefined"), std::string::npos) << text.out;
  }
  // A visible line keeps its chromaticity.
  EXPECT_FALSE(json_of("line:555")["x"].is_null());
}

}  // namespace
}  // namespace candela
