// SIGTERM and SIGINT stop a render or a measurement at its next safe point:
// it writes what was computed, flagged as stopped early, and exits with
// 128 + the signal (143, 130). A second signal exits at once and leaves
// neither the output nor a temporary file behind.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/stop_signals.h"
#include "imaging/exr_reader.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("candela_signals_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A candela child process with stdout and stderr going to files in dir.
class Child {
 public:
  Child(const fs::path& dir, const std::vector<std::string>& args) : err_(dir / "stderr.txt") {
    const std::string out = (dir / "stdout.txt").string(), err = err_.string();
    const std::string binary = test::candela_binary();
    pid_ = fork();
    if (pid_ == 0) {
      const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(o, STDOUT_FILENO);
      dup2(e, STDERR_FILENO);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(binary.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  // Waits until stderr contains text (the command has reached that point), at most `limit`.
  bool wait_for(const std::string& text, std::chrono::milliseconds limit) const {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (read(err_).find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  void signal(int s) const { kill(pid_, s); }
  // The exit code, or -1 if it has not exited within `limit` (or was killed by a signal).
  int exit_code(std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(10ms);
    }
    return -1;
  }
  std::string err() const { return read(err_); }

 private:
  fs::path err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// Files in dir besides the child's stdout and stderr and the scene.
std::vector<std::string> outputs(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != "stdout.txt" && n != "stderr.txt" && n != "scene.json") names.push_back(n);
  }
  return names;
}

const char* const kScene = R"({
  "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "resolution": [32, 32]},
  "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.4, "material": "grey"}],
  "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}],
  "probes": [{"name": "up", "type": "illuminance", "position": [0, 0.5, 0], "normal": [0, 1, 0]}]
})";

void expect_stopped_render(int signal, int expected_code) {
  const fs::path dir = scratch("render_" + std::to_string(signal));
  std::ofstream(dir / "scene.json") << kScene;
  const fs::path exr = dir / "out.exr";
  Child child(dir, {"render", (dir / "scene.json").string(), "--spp", "16777216", "-o", exr.string()});
  ASSERT_TRUE(child.wait_for("candela render: integrator", 30s)) << child.err();
  std::this_thread::sleep_for(300ms);  // into the render loop
  child.signal(signal);
  const int code = child.exit_code(30s);
  EXPECT_EQ(code, expected_code) << child.err();
  ASSERT_TRUE(fs::exists(exr)) << child.err();
  EXPECT_EQ(outputs(dir), std::vector<std::string>{"out.exr"});  // no temporary left
  const ExrChannels e = read_exr_channels(exr);
  EXPECT_EQ(e.attributes.at("candela.stoppedEarly"), "true");
  EXPECT_EQ(e.attributes.at("candela.samplesRequested"), "16777216");
  const long spp = std::stol(e.attributes.at("candela.samplesPerPixel"));
  EXPECT_GE(spp, 1);
  EXPECT_LT(spp, 16777216);
  ASSERT_EQ(e.channels.at("Y").size(), 32u * 32u);
  for (const auto& [name, values] : e.channels)
    for (const float v : values) ASSERT_TRUE(std::isfinite(v)) << name;
  // The top row sees only the environment: 100 cd/m2 within a few per cent after a few samples.
  double top = 0.0;
  for (int x = 0; x < 32; ++x) top += e.channels.at("Y")[static_cast<std::size_t>(x)] / 32.0;
  EXPECT_NEAR(top, 100.0, 5.0);
  EXPECT_NE(child.err().find("stopped early"), std::string::npos) << child.err();
}

TEST(StopSignals, SigtermStopsARenderAndKeepsItsWork) { expect_stopped_render(SIGTERM, 143); }
TEST(StopSignals, SigintStopsARenderAndKeepsItsWork) { expect_stopped_render(SIGINT, 130); }

void expect_stopped_measurement(int signal, int expected_code) {
  const fs::path dir = scratch("measure_" + std::to_string(signal));
  std::ofstream(dir / "scene.json") << kScene;
  const fs::path json = dir / "out.json";
  Child child(dir, {"measure", (dir / "scene.json").string(), "--samples", "1099511627776", "--json", json.string()});
  ASSERT_TRUE(child.wait_for("candela measure: integrator", 30s)) << child.err();
  std::this_thread::sleep_for(300ms);
  child.signal(signal);
  EXPECT_EQ(child.exit_code(30s), expected_code) << child.err();
  ASSERT_TRUE(fs::exists(json)) << child.err();
  EXPECT_EQ(outputs(dir), std::vector<std::string>{"out.json"});
  const auto j = nlohmann::json::parse(read(json));
  EXPECT_EQ(j["run"]["stopped_early"], true);
  const auto& p = j["probes"][0];
  EXPECT_GT(p["samples"].get<std::uint64_t>(), 0u);
  EXPECT_LT(p["samples"].get<std::uint64_t>(), 1099511627776u);
  // The environment's upper half over a horizontal surface: E = pi L = 314.16 lx, within 4 sigma (plus float
  // rounding: the estimate may be nearly noise-free). The sphere lies below the probe's plane.
  const double value = p["value"].get<double>(), se = p["std_error"].get<double>();
  const double exact = std::numbers::pi * 100.0;
  EXPECT_LT(std::abs(value - exact), 4.0 * se + 1e-5 * exact) << value << " +- " << se;
}

TEST(StopSignals, SigtermStopsAMeasurementAndKeepsItsWork) { expect_stopped_measurement(SIGTERM, 143); }
TEST(StopSignals, SigintStopsAMeasurementAndKeepsItsWork) { expect_stopped_measurement(SIGINT, 130); }

// Two signals: the process exits at once and writes nothing. The child is held (SIGSTOP) while both are
// queued, so that the first cannot complete the render and its file before the second arrives.
TEST(StopSignals, ASecondSignalExitsAtOnceWithoutAFile) {
  for (const bool measure : {false, true}) {
    SCOPED_TRACE(measure ? "measure" : "render");
    const fs::path dir = scratch(measure ? "twice_measure" : "twice_render");
    std::ofstream(dir / "scene.json") << kScene;
    const fs::path out = dir / (measure ? "out.json" : "out.exr");
    Child child(dir, measure ? std::vector<std::string>{"measure", (dir / "scene.json").string(), "--samples",
                                                        "1099511627776", "--json", out.string()}
                             : std::vector<std::string>{"render", (dir / "scene.json").string(), "--spp", "16777216",
                                                        "-o", out.string()});
    ASSERT_TRUE(child.wait_for(measure ? "candela measure: integrator" : "candela render: integrator", 30s));
    std::this_thread::sleep_for(300ms);
    child.signal(SIGSTOP);
    child.signal(SIGINT);
    child.signal(SIGTERM);
    child.signal(SIGCONT);
    const int code = child.exit_code(5s);
    EXPECT_TRUE(code == 130 || code == 143) << code << "\n" << child.err();
    EXPECT_TRUE(outputs(dir).empty()) << outputs(dir).front();
  }
}

// In-process: the first signal only sets the flag; the exit code follows it.
TEST(StopSignals, TheFirstSignalSetsTheFlagAndTheExitCode) {
  {
    const StopSignals signals;
    EXPECT_FALSE(signals.stop_flag()->load());
    EXPECT_EQ(signals.received(), 0);
    EXPECT_EQ(signals.exit_code(0), 0);
    raise(SIGTERM);
    EXPECT_TRUE(signals.stop_flag()->load());
    EXPECT_EQ(signals.received(), SIGTERM);
    EXPECT_EQ(signals.exit_code(0), 143);
  }
  const StopSignals again;  // a new one starts clear
  EXPECT_FALSE(again.stop_flag()->load());
  raise(SIGINT);
  EXPECT_EQ(again.exit_code(0), 130);
}

// A second signal exits at once, before the next statement.
TEST(StopSignalsDeathTest, ASecondSignalExitsAtOnce) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path marker = scratch("second") / "reached";
  EXPECT_EXIT(
      {
        const StopSignals signals;
        raise(SIGINT);
        raise(SIGTERM);
        std::ofstream(marker) << "reached";
        std::exit(0);
      },
      testing::ExitedWithCode(143), "");
  EXPECT_FALSE(fs::exists(marker));
}

// The same signal twice in quick succession (timeout and process-group kills deliver one request to a process
// twice) is one request: the loops stop and the work is kept. The same signal 0.3 s later is a second request.
TEST(StopSignalsDeathTest, TheSameSignalTwiceAtOnceIsOneRequest) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const StopSignals signals;
        raise(SIGINT);
        raise(SIGINT);  // handled before raise returns, so it is not merged with the first by the kernel
        std::exit(signals.stop_flag()->load() && signals.exit_code(0) == 130 ? 7 : 1);
      },
      testing::ExitedWithCode(7), "");
  const fs::path marker = scratch("same_later") / "reached";
  EXPECT_EXIT(
      {
        const StopSignals signals;
        raise(SIGINT);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        raise(SIGINT);
        std::ofstream(marker) << "reached";
        std::exit(0);
      },
      testing::ExitedWithCode(130), "");
  EXPECT_FALSE(fs::exists(marker));
}

// A render signalled the way `timeout -s INT` does without --foreground (the process, then its process group
// at once) keeps its work, however the two copies are scheduled.
TEST(StopSignals, ACopyOfTheSignalToTheProcessGroupKeepsTheWork) {
  const fs::path dir = scratch("group_copy");
  // Large enough that the first pass (which a stop always completes) outlasts the gap between the copies, so the
  // second one arrives while the render is still running.
  std::string scene = kScene;
  scene.replace(scene.find("[32, 32]"), 8, "[1024, 1024]");
  std::ofstream(dir / "scene.json") << scene;
  const fs::path out = dir / "out.exr";
  Child child(dir, {"render", (dir / "scene.json").string(), "--spp", "16777216", "-o", out.string()});
  ASSERT_TRUE(child.wait_for("candela render: integrator", 30s));
  child.signal(SIGINT);
  // Long enough for the first to have been handled (two pending copies merge in the kernel), well inside 0.2 s:
  // without the rule the second copy is a second request, which exits without a file.
  std::this_thread::sleep_for(50ms);
  child.signal(SIGINT);
  EXPECT_EQ(child.exit_code(30s), 130) << child.err();
  EXPECT_NE(child.err().find("stopped early"), std::string::npos) << child.err();
  EXPECT_TRUE(fs::exists(out));
}

// A second signal during a write waits for the file to be complete, then exits.
TEST(StopSignalsDeathTest, ASecondSignalWaitsForTheFileBeingWritten) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const fs::path dir = scratch("second_while_writing");
  EXPECT_EXIT(
      {
        const StopSignals signals;
        raise(SIGTERM);
        {
          const StopSignals::Writing writing;
          raise(SIGINT);
          std::ofstream(dir / "complete.txt") << "all of it";
        }
        std::ofstream(dir / "after.txt") << "never";
        std::exit(0);
      },
      testing::ExitedWithCode(130), "a second signal arrived while writing");
  EXPECT_EQ(read(dir / "complete.txt"), "all of it");
  EXPECT_FALSE(fs::exists(dir / "after.txt"));
}

// Parts of a split run stopped by SIGTERM (a scheduler's time limit) keep what they computed and merge with the
// samples they really have: the merged pixel is the count-weighted mean of the parts' pixels.
TEST(StopSignals, SigtermStoppedPartsMergeWithTheirTrueWeights) {
  const fs::path dir = scratch("parts");
  std::ofstream(dir / "scene.json") << kScene;
  std::vector<fs::path> parts;
  for (int k = 0; k < 2; ++k) {
    const fs::path exr = dir / ("part" + std::to_string(k) + ".exr");
    const fs::path child_dir = dir / ("child" + std::to_string(k));
    fs::create_directories(child_dir);
    Child child(child_dir, {"render", (dir / "scene.json").string(), "--spp", "16777216", "--seed", "4", "--part",
                            std::to_string(k) + "/2", "-o", exr.string()});
    ASSERT_TRUE(child.wait_for("candela render: integrator", 30s)) << child.err();
    std::this_thread::sleep_for(std::chrono::milliseconds(200 + 200 * k));  // different amounts of work
    child.signal(SIGTERM);
    ASSERT_EQ(child.exit_code(30s), 143) << child.err();
    parts.push_back(exr);
  }
  std::vector<ExrChannels> p;
  for (const auto& f : parts) p.push_back(read_exr_channels(f));
  for (const auto& part : p) EXPECT_EQ(part.attributes.at("candela.stoppedEarly"), "true");
  const fs::path merged = dir / "merged.exr";
  const auto r = test::run_candela("merge " + parts[0].string() + " " + parts[1].string() + " -o " + merged.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels m = read_exr_channels(merged);
  EXPECT_EQ(m.attributes.at("candela.merge.stoppedEarlyParts"), "0,1");
  const auto& y = m.channels.at("Y");
  ASSERT_EQ(y.size(), 32u * 32u);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double n0 = p[0].channels.at("samples")[i], n1 = p[1].channels.at("samples")[i];
    ASSERT_GE(n0, 1.0);
    ASSERT_GE(n1, 1.0);
    ASSERT_EQ(m.channels.at("samples")[i], n0 + n1) << i;
    const double expected = (n0 * p[0].channels.at("Y")[i] + n1 * p[1].channels.at("Y")[i]) / (n0 + n1);
    ASSERT_NEAR(y[i], expected, 2e-6 * std::abs(expected) + 1e-30) << i;
  }
}

TEST(StopSignals, HelpStatesTheExitCodes) {
  for (const char* command : {"--help", "render --help", "measure --help"}) {
    SCOPED_TRACE(command);
    const auto r = test::run_candela(command);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("Exit codes: 0 done; 1 runtime failure"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("2 bad input"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("130 or 143: stopped by SIGINT (Ctrl-C) or SIGTERM"), std::string::npos) << r.out;
  }
}

}  // namespace
}  // namespace candela
