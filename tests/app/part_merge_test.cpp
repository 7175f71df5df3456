// Split runs: `render/measure --part k/N` and `candela merge` (app/part_option.h,
// app/measure_part.h, imaging/exr_merge.h). Merged parts must equal one run
// with the same seed to float rounding; bad sets must fail with exit code 2
// and a message naming the files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imaging/exr_reader.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("candela_part_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string scene(const char* name) { return std::string(CANDELA_SOURCE_DIR) + "/scenes/" + name; }

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// Every channel a single run and the merge share, compared to float rounding: means (X Y Z, S0.*) within 2e-6 of
// the value, R G B within 2e-6 of |X| + |Y| + |Z| (they are differences of XYZ, so rounding is relative to those),
// stderr.Y within 1e-5 of itself plus 1e-6 of Y (the single run's own stderr.Y has the rounding
// of sum y^2 / n - mean^2 in it).
void expect_images_equal(const ExrChannels& single, const ExrChannels& merged) {
  ASSERT_EQ(single.width, merged.width);
  ASSERT_EQ(single.height, merged.height);
  int spectral = 0;
  for (const auto& [name, a] : single.channels) {
    ASSERT_TRUE(merged.channels.count(name)) << name;
    const auto& b = merged.channels.at(name);
    spectral += name.rfind("S0.", 0) == 0;
    const auto& y = single.channels.at("Y");
    const auto &cx = single.channels.at("X"), &cz = single.channels.at("Z");
    const bool rgb = name == "R" || name == "G" || name == "B";
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double tol = name == "stderr.Y" ? 1e-5 * std::abs(a[i]) + 1e-6 * std::abs(y[i]) + 1e-30
                     : rgb ? 2e-6 * (std::abs(cx[i]) + std::abs(y[i]) + std::abs(cz[i])) + 1e-30
                           : 2e-6 * std::abs(a[i]) + 1e-30;
      worst = std::max(worst, std::abs(a[i] - b[i]) / tol);
      ASSERT_LE(std::abs(a[i] - b[i]), tol) << name << " pixel " << i << ": " << a[i] << " vs " << b[i];
    }
    EXPECT_LE(worst, 1.0) << name;
  }
  EXPECT_GT(spectral, 0);
}

struct RenderRun {
  std::string args;
};

void render_parts(const std::string& args, const fs::path& dir, int n, std::vector<std::string>& files) {
  for (int k = 0; k < n; ++k) {
    const fs::path out = dir / ("part" + std::to_string(k) + ".exr");
    const auto r = test::run_candela("render " + args + " --part " + std::to_string(k) + "/" + std::to_string(n) +
                                     " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << args;
    files.push_back(out.string());
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += " " + x;
  return s;
}

void check_render_merge(const std::string& args, const std::string& name, int spp) {
  const fs::path dir = scratch(name);
  ASSERT_EQ(test::run_candela("render " + args + " -o " + (dir / "single.exr").string()).exit_code, 0);
  std::vector<std::string> parts;
  render_parts(args, dir, 4, parts);
  const fs::path merged = dir / "merged.exr";
  // Merge in a shuffled order: the result does not depend on it.
  const auto r = test::run_candela("merge " + parts[2] + " " + parts[0] + " " + parts[3] + " " + parts[1] + " -o " +
                                   merged.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels a = read_exr_channels(dir / "single.exr"), b = read_exr_channels(merged);
  expect_images_equal(a, b);
  for (float n : b.channels.at("samples")) ASSERT_EQ(n, static_cast<float>(spp));
  EXPECT_EQ(b.attributes.at("candela.merge.parts"), "0,1,2,3");
  EXPECT_EQ(b.attributes.at("candela.merge.missingParts"), "");
  EXPECT_EQ(b.attributes.at("candela.stoppedEarly"), "false");
  EXPECT_EQ(b.attributes.at("candela.samplesPerPixel"), std::to_string(spp));
  EXPECT_EQ(b.pixel_types.at("samples"), "UINT");
  // The parts are disjoint shares: part 1 of 4 of 10 spp has samples 2..5, 3 per pixel.
  const ExrChannels p1 = read_exr_channels(parts[1]);
  EXPECT_EQ(p1.attributes.at("candela.part"), "1/4");
  EXPECT_EQ(p1.attributes.at("candela.part.sampleRange"), std::to_string(spp / 4) + ":" + std::to_string(2 * spp / 4));
  EXPECT_EQ(p1.attributes.at("candela.sceneHash").size(), 16u);
}

TEST(PartMerge, PathRenderPartsMergeToTheSingleRun) {
  // 10 spp in 4 parts: 2, 3, 2, 3 samples per pixel (uneven shares).
  check_render_merge("--spp 10 --seed 7 --resolution 24x18 --spectral 400:700:50 --threads 2", "path_render", 10);
}

TEST(PartMerge, SppmRenderPartsMergeToTheSingleRun) {
  // Pass-based: 4 passes in 4 parts, one pass each (the progressive radius follows the global pass index).
  check_render_merge("--integrator sppm --spp 4 --seed 3 --resolution 16x12 --spectral 400:700:100 --threads 2",
                     "sppm_render", 4);
}

TEST(PartMerge, PhotonRenderPartsMergeToTheSingleRun) {
  check_render_merge("--integrator photon --photons 2000 --spp 4 --seed 5 --resolution 16x12 --spectral 400:700:100 "
                     "--threads 2",
                     "photon_render", 4);
}

void expect_probes_equal(const json& single, const json& merged) {
  ASSERT_EQ(single["probes"].size(), merged["probes"].size());
  for (std::size_t i = 0; i < single["probes"].size(); ++i) {
    const json &a = single["probes"][i], &b = merged["probes"][i];
    EXPECT_EQ(a["name"], b["name"]);
    EXPECT_EQ(a["samples"], b["samples"]) << a["name"];
    EXPECT_NEAR(a["value"].get<double>(), b["value"].get<double>(), 1e-12 * std::abs(a["value"].get<double>()));
    EXPECT_NEAR(a["std_error"].get<double>(), b["std_error"].get<double>(), 1e-9 * a["std_error"].get<double>());
    if (a.contains("bias_estimate") && !a["bias_estimate"].is_null())
      EXPECT_NEAR(a["bias_estimate"].get<double>(), b["bias_estimate"].get<double>(),
                  1e-9 * std::abs(a["bias_estimate"].get<double>()));
    if (a.contains("points"))
      for (std::size_t k = 0; k < a["points"].size(); ++k) {
        const json &p = a["points"][k], &q = b["points"][k];
        EXPECT_NEAR(p["value"].get<double>(), q["value"].get<double>(), 1e-12 * std::abs(p["value"].get<double>()));
        EXPECT_NEAR(p["std_error"].get<double>(), q["std_error"].get<double>(), 1e-9 * p["std_error"].get<double>());
      }
  }
}

std::vector<std::string> measure_parts(const std::string& args, const fs::path& dir, int n, const std::string& extra = "") {
  std::vector<std::string> files;
  for (int k = 0; k < n; ++k) {
    const fs::path out = dir / ("part" + std::to_string(k) + ".json");
    const auto r = test::run_candela("measure " + args + " --part " + std::to_string(k) + "/" + std::to_string(n) +
                                     " --json " + out.string() + (k == 0 ? extra : ""));
    EXPECT_EQ(r.exit_code, 0) << args;
    files.push_back(out.string());
  }
  return files;
}

void check_measure_merge(const std::string& args, const std::string& name) {
  const fs::path dir = scratch(name);
  ASSERT_EQ(test::run_candela("measure " + args + " --json " + (dir / "single.json").string()).exit_code, 0);
  const auto parts = measure_parts(args, dir, 4);
  const fs::path merged = dir / "merged.json";
  const auto r = test::run_candela("merge" + join(parts) + " --json " + merged.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const json a = read_json(dir / "single.json"), b = read_json(merged);
  expect_probes_equal(a, b);
  EXPECT_EQ(b["merged_from"]["parts"], json::array({0, 1, 2, 3}));
  EXPECT_TRUE(b["merged_from"]["missing"].empty());
  EXPECT_FALSE(b["run"]["stopped_early"].get<bool>());
}

TEST(PartMerge, PathMeasurePartsMergeToTheSingleRun) {
  // The office: IES downlights, a grid, a luminance probe; 300 samples in 4 parts of 75.
  check_measure_merge(scene("office.json") + " --samples 300 --seed 11 --threads 2", "path_measure");
}

TEST(PartMerge, SppmMeasurePartsMergeToTheSingleRun) {
  // 10 passes in 4 parts; the bias fit's sums merge too.
  check_measure_merge(scene("caustic.json") + " --integrator sppm --samples 10 --seed 2 --threads 2", "sppm_measure");
}

TEST(PartMerge, PhotonMeasurePartsMergeToTheSingleRun) {
  check_measure_merge(scene("caustic.json") + " --integrator photon --samples 6 --photons 5000 --seed 2 --threads 2",
                      "photon_measure");
}

TEST(PartMerge, MismatchedOrDuplicatePartsFailNamingTheFiles) {
  const fs::path dir = scratch("mismatch");
  const std::string args = "--spp 4 --resolution 8x6";
  const fs::path a = dir / "a.exr", b = dir / "b.exr", c = dir / "c.exr", d = dir / "d.exr";
  ASSERT_EQ(test::run_candela("render " + args + " --seed 1 --part 0/2 -o " + a.string()).exit_code, 0);
  ASSERT_EQ(test::run_candela("render " + args + " --seed 2 --part 1/2 -o " + b.string()).exit_code, 0);
  auto r = test::run_candela("merge " + a.string() + " " + b.string() + " -o " + (dir / "m.exr").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("different settings"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(a.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(b.string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "m.exr"));
  // A different scene: the Cornell box with one value changed.
  std::ifstream in(scene("cornell-box.json"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const fs::path other = dir / "other.json";
  std::ofstream(other) << text << "\n ";  // the same description, other bytes: a different content hash
  ASSERT_EQ(test::run_candela("render " + scene("cornell-box.json") + " " + args + " --part 0/2 -o " + c.string()).exit_code, 0);
  ASSERT_EQ(test::run_candela("render " + other.string() + " " + args + " --part 1/2 -o " + d.string()).exit_code, 0);
  r = test::run_candela("merge " + c.string() + " " + d.string() + " -o " + (dir / "m.exr").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("different scenes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(d.string()), std::string::npos) << r.out;
  r = test::run_candela("merge " + c.string() + " " + c.string() + " -o " + (dir / "m.exr").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("duplicate"), std::string::npos) << r.out;
  // Not a part at all.
  ASSERT_EQ(test::run_candela("render " + args + " -o " + (dir / "whole.exr").string()).exit_code, 0);
  r = test::run_candela("merge " + (dir / "whole.exr").string() + " -o " + (dir / "m.exr").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("whole.exr: candela.part"), std::string::npos) << r.out;

  // Measure parts: different seeds, then duplicates.
  const std::string m = scene("office.json") + " --samples 64";
  const fs::path ja = dir / "a.json", jb = dir / "b.json";
  ASSERT_EQ(test::run_candela("measure " + m + " --seed 1 --part 0/2 --json " + ja.string()).exit_code, 0);
  ASSERT_EQ(test::run_candela("measure " + m + " --seed 2 --part 1/2 --json " + jb.string()).exit_code, 0);
  r = test::run_candela("merge " + ja.string() + " " + jb.string() + " --json " + (dir / "m.json").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("different settings"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(jb.string()), std::string::npos) << r.out;
  r = test::run_candela("merge " + ja.string() + " " + ja.string() + " --json " + (dir / "m.json").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("duplicate"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "m.json"));
  // A part whose moments were damaged: refused, naming the file.
  json broken = read_json(ja);
  broken["probes"][0]["moments"]["points"][0].erase("photopic");
  const fs::path jc = dir / "broken.json";
  std::ofstream(jc) << broken.dump();
  const fs::path jd = dir / "d.json";
  ASSERT_EQ(test::run_candela("measure " + m + " --seed 1 --part 1/2 --json " + jd.string()).exit_code, 0);
  r = test::run_candela("merge " + jc.string() + " " + jd.string() + " --json " + (dir / "m.json").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find(jc.string() + ": probes"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "m.json"));
  // Bad --part values.
  r = test::run_candela("render " + args + " --part 2/2 -o " + (dir / "x.exr").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--part"), std::string::npos) << r.out;
  r = test::run_candela("measure " + m + " --rel-error 0.1 --part 0/2 --json " + (dir / "x.json").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--rel-error"), std::string::npos) << r.out;
}

TEST(PartMerge, IncompleteSetFailsUnlessAllowedAndThenRecordsTheMissingParts) {
  const fs::path dir = scratch("incomplete");
  const std::string args = "--spp 8 --seed 4 --resolution 8x6";
  std::vector<std::string> parts;
  render_parts(args, dir, 4, parts);
  const std::string present = parts[0] + " " + parts[2];
  auto r = test::run_candela("merge " + present + " -o " + (dir / "m.exr").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("parts 1, 3 of 4 are missing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(parts[2]), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "m.exr"));
  r = test::run_candela("merge " + present + " --allow-incomplete -o " + (dir / "m.exr").string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const ExrChannels m = read_exr_channels(dir / "m.exr");
  EXPECT_EQ(m.attributes.at("candela.merge.missingParts"), "1,3");
  EXPECT_EQ(m.attributes.at("candela.merge.parts"), "0,2");
  for (float n : m.channels.at("samples")) ASSERT_EQ(n, 4.0f);  // 2 + 2 of 8

  const std::string margs = scene("office.json") + " --samples 64 --seed 4";
  const auto jparts = measure_parts(margs, dir, 3);
  r = test::run_candela("merge " + jparts[1] + " --json " + (dir / "m.json").string(), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("parts 0, 2 of 3 are missing"), std::string::npos) << r.out;
  r = test::run_candela("merge " + jparts[1] + " --allow-incomplete --json " + (dir / "m.json").string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const json j = read_json(dir / "m.json");
  EXPECT_EQ(j["merged_from"]["missing"], json::array({0, 2}));
  EXPECT_EQ(j["probes"][0]["samples"], 64 * 2 / 3 - 64 / 3);  // part 1 of 3 of 64: samples 21..42
}

// A part stopped by --time keeps what it has (the first sample of each pixel, or the first pass) and merges with
// that weight: the merged pixel is the count-weighted mean of the parts.
TEST(PartMerge, StoppedPartMergesWithItsTrueWeight) {
  const fs::path dir = scratch("stopped");
  const std::string args = "--spp 8 --seed 9 --resolution 12x9 --threads 2";
  std::vector<std::string> parts;
  for (int k = 0; k < 4; ++k) {
    const fs::path out = dir / ("part" + std::to_string(k) + ".exr");
    const std::string stop = k == 1 ? " --time 1e-9" : "";
    ASSERT_EQ(test::run_candela("render " + args + stop + " --part " + std::to_string(k) + "/4 -o " + out.string()).exit_code, 0);
    parts.push_back(out.string());
  }
  std::vector<ExrChannels> p;
  for (const auto& f : parts) p.push_back(read_exr_channels(f));
  EXPECT_EQ(p[1].attributes.at("candela.stoppedEarly"), "true");
  for (float n : p[1].channels.at("samples")) ASSERT_EQ(n, 1.0f);  // the first pass (1 sample) always completes
  const auto r = test::run_candela("merge" + join(parts) + " -o " + (dir / "m.exr").string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("stopped early"), std::string::npos) << r.out;
  const ExrChannels m = read_exr_channels(dir / "m.exr");
  EXPECT_EQ(m.attributes.at("candela.merge.stoppedEarlyParts"), "1");
  EXPECT_EQ(m.attributes.at("candela.stoppedEarly"), "true");
  EXPECT_EQ(m.attributes.at("candela.samplesPerPixel"), "7");
  const auto& y = m.channels.at("Y");
  for (std::size_t i = 0; i < y.size(); ++i) {
    double sum = 0.0, n = 0.0;
    for (const auto& part : p) sum += part.channels.at("samples")[i] * part.channels.at("Y")[i], n += part.channels.at("samples")[i];
    ASSERT_EQ(n, 7.0);
    ASSERT_NEAR(y[i], sum / n, 1e-6 * std::abs(sum / n) + 1e-30) << i;
  }

  // Measure (photon: passes): part 0 stopped after its first pass of 2.
  const std::string margs = scene("caustic.json") + " --integrator photon --photons 3000 --samples 8 --seed 1";
  const auto jparts = measure_parts(margs, dir, 4, " --time 1e-9");
  const json j0 = read_json(jparts[0]);
  EXPECT_TRUE(j0["run"]["stopped_early"].get<bool>());
  EXPECT_EQ(j0["probes"][0]["samples"], 1);
  const auto rm = test::run_candela("merge" + join(jparts) + " --json " + (dir / "m.json").string(), true);
  ASSERT_EQ(rm.exit_code, 0) << rm.out;
  const json jm = read_json(dir / "m.json");
  EXPECT_EQ(jm["merged_from"]["stopped_early_parts"], json::array({0}));
  EXPECT_TRUE(jm["run"]["stopped_early"].get<bool>());
  EXPECT_EQ(jm["probes"][0]["samples"], 7);
  double sum = 0.0;
  for (const auto& f : jparts) {
    const json j = read_json(f);
    sum += j["probes"][0]["value"].get<double>() * j["probes"][0]["samples"].get<double>();
  }
  EXPECT_NEAR(jm["probes"][0]["value"].get<double>(), sum / 7.0, 1e-12 * std::abs(sum / 7.0));
}

TEST(PartMerge, PartOutputIsTheSameOnOneAndTwoThreads) {
  const fs::path dir = scratch("threads");
  const std::string args = "--spp 9 --seed 6 --resolution 20x15 --spectral 400:700:50 --part 1/3";
  const fs::path a = dir / "t1.exr", b = dir / "t2.exr";
  ASSERT_EQ(test::run_candela("render " + args + " --threads 1 -o " + a.string()).exit_code, 0);
  ASSERT_EQ(test::run_candela("render " + args + " --threads 2 -o " + b.string()).exit_code, 0);
  const ExrChannels x = read_exr_channels(a), y = read_exr_channels(b);
  ASSERT_EQ(x.channels.size(), y.channels.size());
  for (const auto& [name, v] : x.channels) EXPECT_EQ(v, y.channels.at(name)) << name;
  const std::string m = scene("office.json") + " --samples 90 --seed 6 --part 2/3";
  const fs::path ja = dir / "t1.json", jb = dir / "t2.json";
  ASSERT_EQ(test::run_candela("measure " + m + " --threads 1 --json " + ja.string()).exit_code, 0);
  ASSERT_EQ(test::run_candela("measure " + m + " --threads 2 --json " + jb.string()).exit_code, 0);
  const json p = read_json(ja), q = read_json(jb);
  for (std::size_t i = 0; i < p["probes"].size(); ++i) {
    EXPECT_EQ(p["probes"][i]["value"], q["probes"][i]["value"]);
    EXPECT_EQ(p["probes"][i]["std_error"], q["probes"][i]["std_error"]);
    EXPECT_EQ(p["probes"][i]["moments"], q["probes"][i]["moments"]);
  }
}

}  // namespace
}  // namespace candela
