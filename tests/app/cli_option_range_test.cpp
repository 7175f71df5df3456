// Every numeric option of every subcommand, given a value out of its range or
// no number at all, ends in one short line naming the option and exit code 2,
// and writes nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

struct OptionCase {
  std::string command;           // "render", "measure", "spectrum"
  std::string option;            // "--spp"
  std::vector<std::string> bad;  // besides the values no option takes (kNeverValid)
};

// Not a number, not finite, or beyond any option's range.
const std::vector<std::string> kNeverValid = {"nan", "inf", "1e30", "99999999999999999999", "abc"};

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// Runs every bad value of every option (four processes at a time) and checks each result; returns how many ran.
int check_rejected(const std::vector<OptionCase>& options) {
  // One directory per test (the tests run in parallel).
  const fs::path dir = fs::path(testing::TempDir()) /
                       (std::string("candela_option_range_") + testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  const std::string cornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const std::string office = std::string(CANDELA_SOURCE_DIR) + "/scenes/office.json";
  struct Run {
    std::string label;
    fs::path out;
    std::future<test::CommandResult> result;
    std::string option;
    std::string command;
  };
  std::vector<Run> runs;
  int n = 0;
  for (const OptionCase& c : options) {
    std::vector<std::string> values = c.bad;
    values.insert(values.end(), kNeverValid.begin(), kNeverValid.end());
    for (const std::string& v : values) {
      const fs::path out = dir / ("out" + std::to_string(n++));
      fs::remove(out);
      // The option last, so that it overrides the command's own choice of the same option.
      std::string args = c.command + " ";
      if (c.command == "render") args += cornell + " --resolution 4x4 --spp 1 -o " + out.string();
      if (c.command == "measure") args += office + " --samples 4 --json " + out.string();
      args += " " + c.option + "='" + v + "'";
      runs.push_back({c.command + " " + c.option + "=" + v, out, {}, c.option, c.command});
      runs.back().result = std::async(std::launch::deferred, [args] { return test::run_candela(args, true); });
    }
  }
  for (std::size_t i = 0; i < runs.size(); i += 4) {
    // Start up to four at once.
    std::vector<std::future<test::CommandResult>> batch;
    for (std::size_t k = i; k < std::min(runs.size(), i + 4); ++k)
      batch.push_back(std::async(std::launch::async, [&r = runs[k]] { return r.result.get(); }));
    for (std::size_t k = i; k < std::min(runs.size(), i + 4); ++k) {
      const test::CommandResult r = batch[k - i].get();
      const Run& run = runs[k];
      SCOPED_TRACE(run.label);
      EXPECT_EQ(r.exit_code, 2) << r.out;
      EXPECT_EQ(lines(r.out), 1u) << r.out;
      EXPECT_LT(r.out.size(), 200u) << r.out;
      EXPECT_NE(r.out.find(run.option), std::string::npos) << r.out;
      EXPECT_EQ(r.out.rfind("candela " + run.command + ": ", 0), 0u) << r.out;
      EXPECT_FALSE(fs::exists(run.out)) << r.out;
    }
  }
  return static_cast<int>(runs.size());
}

TEST(CliOptionRange, RenderOptions) {
  const int n = check_rejected({
      {"render", "--spp", {"0", "-1", "2.5", "16777217"}},
      {"render", "--time", {"0", "-1"}},
      {"render", "--threads", {"0", "-1", "1.5"}},
      {"render", "--seed", {"-1", "1.5", "18446744073709551616"}},
      {"render", "--exposure", {"65", "-65"}},
      {"render", "--resolution", {"0x0", "-5x5", "5x0", "65537x1", "1e30x1", "99999999999999999999x5", "5"}},
      {"render", "--spectral", {"0:0:0", "780:380:10", "380:780:0", "380:780:-5", "nan:780:10", "380:1e30:10"}},
  });
  EXPECT_EQ(n, 27 + 7 * 5);
}

TEST(CliOptionRange, IntegratorOptions) {
  const int n = check_rejected({
      {"render", "--photons", {"0", "-1", "4294967297"}},
      {"render", "--caustic-photons", {"0", "-1"}},
      {"render", "--k", {"0", "1", "-1", "100001"}},
      {"render", "--gather-rays", {"-1", "4097"}},
      {"render", "--alpha", {"0", "1", "-1"}},
      {"render", "--initial-radius", {"0", "-1"}},
      {"render", "--sppm-photons", {"0", "-1"}},
  });
  EXPECT_EQ(n, 18 + 7 * 5);
}

TEST(CliOptionRange, MeasureAndSpectrumOptions) {
  const int n = check_rejected({
      {"measure", "--samples", {"0", "-1", "2.5"}},
      {"measure", "--rel-error", {"0", "-1", "2"}},
      {"measure", "--time", {"0", "-1"}},
      {"measure", "--seed", {"-1", "1.5"}},
      {"measure", "--threads", {"0", "-1"}},
      {"measure", "--k", {"1"}},  // the integrator options are the same code as render's
  });
  EXPECT_EQ(n, 13 + 6 * 5);
  EXPECT_EQ(check_rejected({{"spectrum", "--radiance", {"-1", "-0.5"}}}), 2 + 5);
}

// The values just inside the ranges are accepted (so the checks above reject values, not options).
TEST(CliOptionRange, BoundaryValuesAreAccepted) {
  const std::string cornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const fs::path out = fs::path(testing::TempDir()) / "candela_option_range_ok.exr";
  for (const std::string& opts : {std::string("--spp=1 --threads=1 --seed=18446744073709551615 --exposure=-64"),
                                  std::string("--spp=1 --time=1e9 --gather-rays=0 --k=2 --alpha=0.99")}) {
    SCOPED_TRACE(opts);
    fs::remove(out);
    const auto r = test::run_candela("render " + cornell + " --resolution 4x4 " + opts + " -o " + out.string(), true);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_TRUE(fs::exists(out));
  }
}

}  // namespace
}  // namespace candela
