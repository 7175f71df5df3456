// `--light-selection` on the command line (app/light_selection_option.h): render and converge take power, uniform
// and spatial; another value is one line naming the option, exit 2, and no file. A spatial render of the office
// agrees with the default render over the whole image within their combined standard error.
#include "app/light_selection_option.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "imaging/exr_reader.h"
#include "imaging/scratch_directory.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

TEST(LightSelectionOption, ParsesItsThreeValues) {
  EXPECT_EQ(parse_light_selection("power"), LightSelection::power);
  EXPECT_EQ(parse_light_selection("uniform"), LightSelection::uniform);
  EXPECT_EQ(parse_light_selection("spatial"), LightSelection::spatial);
  EXPECT_THROW(parse_light_selection("nearest"), std::invalid_argument);
}

TEST(LightSelectionOption, SpatialRenderAgreesWithTheDefaultAndBadValuesExitTwo) {
  const test::ScratchDirectory dir;
  const std::string office = std::string(CANDELA_SOURCE_DIR) + "/scenes/office.json";
  const auto mean_and_error = [](const fs::path& exr) {
    const ExrChannels e = read_exr_channels(exr);
    const auto& y = e.channels.at("Y");
    const auto& s = e.channels.at("stderr.Y");
    double sum = 0.0, var = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) sum += y[i], var += static_cast<double>(s[i]) * s[i];
    const double n = static_cast<double>(y.size());
    return std::pair<double, double>{sum / n, std::sqrt(var) / n};
  };
  const auto power = test::run_candela("render " + office + " -o " + (dir / "p.exr").string() +
                                           " --resolution 40x30 --spp 16 --seed 1",
                                       true);
  ASSERT_EQ(power.exit_code, 0) << power.out;
  const auto spatial = test::run_candela("render " + office + " -o " + (dir / "s.exr").string() +
                                             " --resolution 40x30 --spp 16 --seed 2 --light-selection spatial",
                                         true);
  ASSERT_EQ(spatial.exit_code, 0) << spatial.out;
  const auto [pm, pe] = mean_and_error(dir / "p.exr");
  const auto [sm, se] = mean_and_error(dir / "s.exr");
  EXPECT_LT(std::abs(pm - sm), 4.0 * std::hypot(pe, se)) << pm << " +- " << pe << " against " << sm << " +- " << se;
  for (const std::string command : {"render", "converge"}) {
    const std::string output = command == "render" ? " -o " : " --csv ";
    const auto bad = test::run_candela(command + " " + office + output + (dir / "b.exr").string() +
                                           " --light-selection nearest --time 1",
                                       true);
    EXPECT_EQ(bad.exit_code, 2) << command << ": " << bad.out;
    EXPECT_NE(bad.out.find("--light-selection"), std::string::npos) << command << ": " << bad.out;
    EXPECT_FALSE(fs::exists(dir / "b.exr"));
  }
}

}  // namespace
}  // namespace candela
