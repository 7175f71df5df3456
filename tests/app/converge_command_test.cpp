#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "integrator,time_s,samples,probe,value,std_error,reference,rel_error";

struct CsvRow {
  std::string integrator, probe;
  double time_s = 0.0;
  double samples = 0.0;
  std::string value, std_error, reference, rel_error;  // as written: empty when unknown
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string x;
  while (std::getline(s, x, ',')) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

// The rows of a converge CSV; fails the test unless the header is exactly the documented one.
std::vector<CsvRow> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, kHeader);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    const auto f = split(line);
    EXPECT_EQ(f.size(), 8u) << line;
    if (f.size() != 8) continue;
    rows.push_back({f[0], f[3], std::stod(f[1]), std::stod(f[2]), f[4], f[5], f[6], f[7]});
  }
  return rows;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / name;
  fs::create_directories(dir);
  return dir;
}

// An integrating sphere (rho 0.5, a 1000 lm point light at its centre): E = Phi / (4 pi r^2 (1 - rho)) on the wall
// exactly, for every integrator (on a sphere a radial density kernel integrates a uniform photon density exactly,
// whatever its radius, and max_depth is unlimited, so none of the three is biased here; see
// tests/integrators/probe_analytic_more_test.cpp). Few photons per pass, so that 1 s holds many passes.
const double kSphereExact = 1000.0 / (4.0 * std::numbers::pi * 0.5);

fs::path write_sphere_scene(const fs::path& dir) {
  const fs::path scene = dir / "sphere.json";
  char reference[64];
  std::snprintf(reference, sizeof reference, "%.10g", kSphereExact);
  std::ofstream(scene) << R"({"render": {"max_depth": 100000},
    "materials": {"wall": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}],
    "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65", "flux": 1000}],
    "probes": [{"name": "wall", "type": "illuminance", "position": [0, -1, 0], "normal": [0, 1, 0],
                "reference": )" << reference << R"J(, "reference_source": "Phi / (4 pi r^2 (1 - rho))"}]})J";
  return scene;
}

// The CSV: the exact header, rows for each integrator asked, time and samples never falling, rel_error as
// |value - reference| / reference, and the last estimate within 4 sigma of the exact value.
TEST(ConvergeCommand, ProbeCsvAgainstAnExactReference) {
  const fs::path dir = scratch("candela_converge_probes");
  const fs::path scene = write_sphere_scene(dir), csv = dir / "out.csv";
  const auto r = test::run_candela("converge " + scene.string() + " --integrators path,photon,sppm --time 1 --seed 2 "
                                   "--photons 4000 --sppm-photons 4000 --initial-radius 0.25 --csv " +
                                   csv.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto rows = read_csv(csv);
  std::map<std::string, std::vector<CsvRow>> by;
  for (const auto& row : rows) by[row.integrator].push_back(row);
  ASSERT_EQ(by.size(), 3u);
  for (const char* name : {"path", "photon", "sppm"}) {
    const auto& v = by[name];
    ASSERT_GE(v.size(), 3u) << name;
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_EQ(v[i].probe, "wall");
      // Within the budget: a step starts only when its predicted end is within 1 s (loose: the machine is shared).
      EXPECT_LE(v[i].time_s, 3.0) << name;
      ASSERT_FALSE(v[i].value.empty());
      ASSERT_FALSE(v[i].reference.empty());
      const double value = std::stod(v[i].value), reference = std::stod(v[i].reference);
      EXPECT_NEAR(reference, kSphereExact, 1e-6 * kSphereExact);
      ASSERT_FALSE(v[i].rel_error.empty());
      EXPECT_NEAR(std::stod(v[i].rel_error), std::abs(value - reference) / reference, 1e-8) << name;
      if (i == 0) continue;
      EXPECT_GE(v[i].time_s, v[i - 1].time_s) << name;
      EXPECT_GE(v[i].samples, v[i - 1].samples) << name;
    }
    const CsvRow& last = v.back();
    ASSERT_FALSE(last.std_error.empty()) << name;
    const double value = std::stod(last.value), se = std::stod(last.std_error);
    EXPECT_GT(se, 0.0) << name;
    EXPECT_LT(se, 0.2 * kSphereExact) << name;  // a real error bar, not a placeholder
    EXPECT_LT(std::abs(value - kSphereExact), 4.0 * se) << name << ": " << value << " +- " << se;
  }
}

TEST(ConvergeCommand, BadOptionsAreOneLineAndExitTwo) {
  const fs::path dir = scratch("candela_converge_bad");
  const fs::path scene = write_sphere_scene(dir), csv = dir / "out.csv";
  for (const std::string args : {"--integrators path,bogus --time 1", "--integrators path --integrator photon", "--time 0", "--time -1", "--time abc",
                                 "--integrators '' --time 1", "--integrators path,path --time 1"}) {
    const auto r = test::run_candela("converge " + scene.string() + " --csv " + csv.string() + " " + args, true);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    std::string out = r.out;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    EXPECT_EQ(out.find('\n'), std::string::npos) << args << ": more than one line: " << r.out;
    EXPECT_NE(out.find(args.find("--time") == 0 ? "--time" : "--integrators"), std::string::npos) << args << ": " << r.out;
    EXPECT_FALSE(fs::exists(csv)) << args;
  }
}

// A small lit plane seen by a camera; the reference is a deeper render of it with another seed.
fs::path write_image_scene(const fs::path& dir) {
  const fs::path scene = dir / "plane.json";
  std::ofstream(scene) << R"({"render": {"max_depth": 4},
    "camera": {"position": [0, 1, 2], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 50, "resolution": [48, 32]},
    "materials": {"w": {"type": "lambert", "reflectance": 0.6}},
    "shapes": [{"type": "rectangle", "corner": [-1, 0, 1], "edge1": [2, 0, 0], "edge2": [0, 0, -2], "material": "w"},
               {"type": "sphere", "center": [0, 0.3, 0], "radius": 0.3, "material": "w"},
               {"type": "sphere", "center": [0.5, 1.2, 0.3], "radius": 0.15, "material": "w",
                "emission": {"spectrum": "D65", "luminance": 2000}}]})";
  return scene;
}

// The reference's own noise is taken out of the MSE; from the first checkpoint (1 sample per pixel) to the last the
// relative MSE falls by more than 4 of its standard errors.
TEST(ConvergeCommand, ImageRowsAgainstAReferenceRender) {
  const fs::path dir = scratch("candela_converge_image");
  const fs::path scene = write_image_scene(dir), ref = dir / "ref.exr", csv = dir / "image.csv";
  auto r = test::run_candela("render " + scene.string() + " --spp 1024 --seed 99 -o " + ref.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = test::run_candela("converge " + scene.string() + " --integrators path --time 1 --reference " + ref.string() +
                            " --csv " + csv.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto rows = read_csv(csv);
  std::vector<CsvRow> rel, rmse;
  for (const auto& row : rows) {
    EXPECT_EQ(row.integrator, "path");
    if (row.probe == "image:relMSE") rel.push_back(row);
    else if (row.probe == "image:rmse_Y") rmse.push_back(row);
    else ADD_FAILURE() << "unexpected probe " << row.probe;
  }
  ASSERT_GE(rel.size(), 3u);
  ASSERT_EQ(rel.size(), rmse.size());
  EXPECT_EQ(rel.front().samples, 1.0);
  for (std::size_t i = 1; i < rel.size(); ++i) {
    EXPECT_GE(rel[i].time_s, rel[i - 1].time_s);
    EXPECT_GT(rel[i].samples, rel[i - 1].samples);
  }
  const double first = std::stod(rel.front().value), last = std::stod(rel.back().value);
  const double se_first = std::stod(rel.front().std_error), se_last = std::stod(rel.back().std_error);
  EXPECT_GT(first - last, 4.0 * std::hypot(se_first, se_last)) << first << " -> " << last;
  // An unbiased estimator: relMSE ~ 1 / samples (within a factor 3, the noise of the corrected estimate aside).
  const double predicted = first / rel.back().samples;
  EXPECT_LT(last, 3.0 * predicted + 4.0 * se_last) << last << " vs " << predicted;
  // rmse_Y is the square root of the absolute MSE: where it is given, rmse^2 / relMSE is the same (the reference's
  // mean square of Y) at every checkpoint.
  ASSERT_FALSE(rmse.front().value.empty());
  const double scale = std::pow(std::stod(rmse.front().value), 2) / first;
  for (std::size_t i = 0; i < rel.size(); ++i) {
    if (!rmse[i].value.empty()) {
      EXPECT_NEAR(std::pow(std::stod(rmse[i].value), 2) / std::stod(rel[i].value), scale, 1e-6 * scale);
    }
  }
}

TEST(ConvergeCommand, MismatchedReferenceResolutionIsAClearError) {
  const fs::path dir = scratch("candela_converge_mismatch");
  const fs::path scene = write_image_scene(dir), ref = dir / "small.exr", csv = dir / "image.csv";
  auto r = test::run_candela("render " + scene.string() + " --spp 4 --resolution 12x8 -o " + ref.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = test::run_candela("converge " + scene.string() + " --integrators path --time 1 --reference " + ref.string() +
                            " --csv " + csv.string(), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(ref.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("12x8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("48x32"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(csv));
  // A file that is not an EXR names itself too.
  std::ofstream(dir / "not.exr") << "text";
  r = test::run_candela("converge " + scene.string() + " --time 1 --reference " + (dir / "not.exr").string() + " --csv " +
                            csv.string(), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("not.exr"), std::string::npos) << r.out;
}

// scripts/plot-convergence turns a CSV into a PNG (when gnuplot is installed; otherwise the test says it skipped).
TEST(PlotConvergence, WritesAPngFromTheCsv) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not installed (Debian: apt-get install gnuplot-nox; scripts/setup installs it), so "
                    "scripts/plot-convergence cannot be tried here";
  const fs::path dir = scratch("candela_converge_plot");
  const fs::path csv = dir / "plot.csv", png = dir / "plot.png";
  std::ofstream(csv) << kHeader << "\n"
                     << "path,0.1,1024,p,10.5,0.4,10,0.05\npath,0.2,2048,p,10.3,0.3,10,0.03\n"
                     << "path,0.4,4096,p,10.1,0.2,10,0.01\nsppm,0.1,1,p,9,,10,0.1\nsppm,0.3,2,p,9.5,0.5,10,0.05\n";
  fs::remove(png);
  const std::string script = std::string(CANDELA_SOURCE_DIR) + "/scripts/plot-convergence";
  const auto r = std::system((script + " " + csv.string() + " " + png.string()).c_str());
  ASSERT_EQ(r, 0);
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 1000u);
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  // A CSV with another header is refused, and no PNG is left behind.
  std::ofstream(dir / "bad.csv") << "time_s,name\n1,2\n";
  EXPECT_NE(std::system((script + " " + (dir / "bad.csv").string() + " " + (dir / "bad.png").string() + " 2>/dev/null").c_str()), 0);
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace candela
