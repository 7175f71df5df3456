// The integrator choice through the command line: --integrator on measure and
// render, the scene key render.integrator, what the run record, the EXR
// attributes and `candela info` say about it.

#include <gtest/gtest.h>

#include <cmath>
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
  const fs::path dir = fs::path(testing::TempDir()) / ("candela_integrator_cli_" + name);
  fs::create_directories(dir);
  return dir;
}

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A point light of 1000 cd at (2, 2.6, 0) over a mirror floor; a black plate at y = 1 facing down holds the probe.
// The probe sees only the light's mirror image at (2, -2.6, 0): E = I cos(theta) / d^2, d^2 = 2^2 + 3.6^2,
// cos(theta) = 3.6 / d (51.5396 lx; the reflected ray to the probe passes the plate at x = 1.1, outside it).
// The light is above the plate, which faces away from it, and black: nothing else reaches the probe.
constexpr const char* kMirrorScene = R"({
  "materials": {"mirror": {"type": "mirror", "reflectance": 1}, "black": {"type": "lambert", "reflectance": 0}},
  "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "mirror"},
             {"type": "rectangle", "corner": [-0.5, 1, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "black"}],
  "lights": [{"type": "point", "position": [2, 2.6, 0], "spectrum": "A", "intensity": 1000}],
  "probes": [{"name": "plate", "type": "illuminance", "position": [0, 1, 0], "normal": [0, -1, 0]}]
})";

double mirror_exact() {
  const double d2 = 4.0 + 3.6 * 3.6;
  return 1000.0 * (3.6 / std::sqrt(d2)) / d2;
}

TEST(IntegratorCli, MeasureWarnsWhenThePathTracerCannotReachALight) {
  const fs::path dir = scratch("measure_path");
  const fs::path scene = write(dir / "mirror.json", kMirrorScene), json = dir / "out.json";
  const auto r = test::run_candela("measure " + scene.string() + " --integrator path --samples 256 --json " +
                                       json.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = read_json(json);
  const auto& probe = j["probes"][0];
  ASSERT_FALSE(probe["warnings"].empty()) << probe.dump(2);
  bool names_photon = false;
  for (const auto& w : probe["warnings"]) names_photon |= w.get<std::string>().find("--integrator photon") != std::string::npos;
  EXPECT_TRUE(names_photon) << probe["warnings"].dump();
  // The path tracer cannot sample light from a delta light through a mirror: exactly nothing arrives.
  EXPECT_EQ(probe["value"].get<double>(), 0.0);
  EXPECT_EQ(j["run"]["integrator"]["name"], "path");
  EXPECT_NE(r.out.find("candela measure: warning: probe plate:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--integrator photon"), std::string::npos) << r.out;
}

// The photon integrator's caustic map finds the image source: within 4 standard errors (over 16 passes) plus 1 %
// (the kernel-disk bias of a smooth cos^3 falloff, below 2e-4 relative, derived in photon_integrator_test.cpp;
// the rest covers the difference between 4 sigma estimated from 16 passes and the true 4 sigma).
TEST(IntegratorCli, MeasureWithPhotonFindsTheImageSource) {
  const fs::path dir = scratch("measure_photon");
  const fs::path scene = write(dir / "mirror.json", kMirrorScene), json = dir / "out.json";
  const auto r = test::run_candela("measure " + scene.string() + " --integrator photon --samples 16 --seed 3 --json " +
                                       json.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = read_json(json);
  const auto& probe = j["probes"][0];
  const double value = probe["value"].get<double>(), se = probe["std_error"].get<double>(), exact = mirror_exact();
  std::printf("photon through the mirror: %.4f +- %.4f lx (%.2f %%), exact %.4f (%+.2f sigma)\n", value, se,
              100.0 * se / exact, exact, (value - exact) / se);
  EXPECT_GT(se, 0.0);
  EXPECT_LT(se, 0.05 * exact);  // the test has teeth: 4 sigma + 1 % is well below the value
  EXPECT_LT(std::abs(value - exact), 4.0 * se + 0.01 * exact) << value << " vs " << exact;
  EXPECT_TRUE(probe["warnings"].empty()) << probe["warnings"].dump();
  EXPECT_EQ(j["run"]["integrator"]["name"], "photon");
  EXPECT_EQ(j["run"]["integrator"]["reason"], "requested");
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
}

TEST(IntegratorCli, AutoTakesPhotonForASpecularChain) {
  const fs::path dir = scratch("measure_auto");
  const fs::path scene = write(dir / "mirror.json", kMirrorScene), json = dir / "out.json";
  const auto r = test::run_candela("measure " + scene.string() + " --samples 2 --caustic-photons 20000 --json " +
                                   json.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = read_json(json);
  const auto& integrator = j["run"]["integrator"];
  EXPECT_EQ(integrator["name"], "photon");
  const std::string reason = integrator["reason"].get<std::string>();
  EXPECT_NE(reason.find("auto"), std::string::npos) << reason;
  EXPECT_NE(reason.find("specular"), std::string::npos) << reason;
  EXPECT_NE(reason.find("delta light"), std::string::npos) << reason;
  EXPECT_EQ(integrator["parameters"]["caustic_photons_per_pass"].get<std::int64_t>(), 20000);
  EXPECT_TRUE(j["probes"][0]["warnings"].empty());
}

TEST(IntegratorCli, NoSpecularSurfaceNoWarnings) {
  const fs::path dir = scratch("measure_diffuse");
  const fs::path scene = write(dir / "diffuse.json", R"({
    "materials": {"w": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "w"}],
    "lights": [{"type": "point", "position": [2, 2.6, 0], "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "up", "type": "illuminance", "position": [0, 1, 0], "normal": [0, -1, 0]}]
  })");
  const fs::path json = dir / "out.json";
  for (const char* integrator : {"path", "auto"}) {
    const auto r = test::run_candela("measure " + scene.string() + " --samples 64 --integrator " +
                                     std::string(integrator) + " --json " + json.string());
    ASSERT_EQ(r.exit_code, 0) << integrator << ": " << r.out;
    const auto j = read_json(json);
    ASSERT_TRUE(j["probes"][0]["warnings"].is_array()) << integrator;
    EXPECT_TRUE(j["probes"][0]["warnings"].empty()) << integrator << ": " << j["probes"][0]["warnings"].dump();
    EXPECT_EQ(j["run"]["integrator"]["name"], "path") << integrator;
    EXPECT_GT(j["probes"][0]["value"].get<double>(), 0.0) << integrator;  // the lit floor, seen from above
  }
}

TEST(IntegratorCli, RenderWithPhotonNamesItInTheExr) {
  const fs::path dir = scratch("render_photon");
  const fs::path exr = dir / "out.exr";
  const std::string cornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const auto r = test::run_candela("render " + cornell + " --integrator photon --photons 3000 --k 20 --gather-rays 2 "
                                   "--resolution 6x4 --spp 2 -o " + exr.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("integrator photon (requested)"), std::string::npos) << r.out;
  const ExrChannels e = read_exr_channels(exr);
  EXPECT_EQ(e.width, 6);
  EXPECT_EQ(e.height, 4);
  const auto& a = e.attributes;
  EXPECT_EQ(a.at("candela.integrator"), "photon");
  EXPECT_EQ(a.at("candela.integratorReason"), "requested");
  EXPECT_EQ(a.at("candela.integrator.global_photons_per_pass"), "3000");
  EXPECT_EQ(a.at("candela.integrator.global_k"), "20");
  EXPECT_EQ(a.at("candela.integrator.gather_rays"), "2");
  EXPECT_EQ(a.at("candela.integrator.kernel"), "epanechnikov");
  EXPECT_EQ(a.at("candela.integrator.max_depth"), "16");
  EXPECT_EQ(a.at("candela.integrator.global_map"), "yes");
  EXPECT_EQ(a.at("candela.integrator.caustic_map"), "no");  // the Cornell box has no specular surface
  EXPECT_FALSE(a.count("candela.integrator.caustic_photons_per_pass"));
  EXPECT_NE(a.at("candela.stderrMeaning").find("independent passes"), std::string::npos) << a.at("candela.stderrMeaning");
  EXPECT_FALSE(a.count("candela.warning0"));
  EXPECT_EQ(a.at("candela.samplesPerPixel"), "2");
  // The same scene by default: the path tracer, whose error bars mean something else.
  const fs::path path_exr = dir / "path.exr";
  ASSERT_EQ(test::run_candela("render " + cornell + " --resolution 6x4 --spp 2 -o " + path_exr.string()).exit_code, 0);
  const ExrChannels p = read_exr_channels(path_exr);
  EXPECT_EQ(p.attributes.at("candela.integrator"), "path");
  EXPECT_NE(p.attributes.at("candela.stderrMeaning"), a.at("candela.stderrMeaning"));
}

TEST(IntegratorCli, UnknownIntegratorExitsTwoWithOneLine) {
  const fs::path dir = scratch("render_bad");
  const std::string cornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const fs::path exr = dir / "never.exr";
  fs::remove(exr);
  const auto bogus = test::run_candela("render " + cornell + " --integrator bogus --resolution 4x4 -o " + exr.string(), true);
  EXPECT_EQ(bogus.exit_code, 2) << bogus.out;
  // One line naming the option and the value.
  const std::string first = bogus.out.substr(0, bogus.out.find('\n'));
  EXPECT_NE(first.find("--integrator"), std::string::npos) << bogus.out;
  EXPECT_NE(first.find("bogus"), std::string::npos) << bogus.out;
  EXPECT_LE(count_lines(bogus.out), 2) << bogus.out;
  EXPECT_FALSE(fs::exists(exr));
}

TEST(IntegratorCli, SceneKeyRenderIntegrator) {
  const fs::path dir = scratch("scene_key");
  std::ifstream in(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json");
  nlohmann::json cornell = nlohmann::json::parse(in);
  cornell["render"]["integrator"] = "photon";
  const fs::path photon_scene = write(dir / "photon.json", cornell.dump()), exr = dir / "out.exr";
  const auto r = test::run_candela("render " + photon_scene.string() + " --photons 2000 --resolution 4x4 --spp 1 -o " +
                                   exr.string(), true);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(read_exr_channels(exr).attributes.at("candela.integrator"), "photon");
  // The command line overrides the scene.
  const auto over = test::run_candela("render " + photon_scene.string() + " --integrator path --resolution 4x4 --spp 1 -o " +
                                      exr.string(), true);
  ASSERT_EQ(over.exit_code, 0) << over.out;
  EXPECT_EQ(read_exr_channels(exr).attributes.at("candela.integrator"), "path");

  cornell["render"]["integrator"] = "nope";
  const fs::path bad = write(dir / "nope.json", cornell.dump());
  for (const std::string command : {"render", "measure", "info"}) {
    const auto e = test::run_candela(command + " " + bad.string() + (command == "render" ? " -o " + (dir / "x.exr").string() : ""), true);
    EXPECT_EQ(e.exit_code, 2) << command << ": " << e.out;
    EXPECT_NE(e.out.find(bad.string()), std::string::npos) << command << ": " << e.out;
    EXPECT_NE(e.out.find("render.integrator"), std::string::npos) << command << ": " << e.out;
    EXPECT_NE(e.out.find("nope"), std::string::npos) << command << ": " << e.out;
  }
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
}

TEST(IntegratorCli, InfoPrintsThePlan) {
  const fs::path dir = scratch("info");
  const fs::path mirror = write(dir / "mirror.json", kMirrorScene);
  const auto text = test::run_candela("info " + mirror.string());
  ASSERT_EQ(text.exit_code, 0) << text.out;
  EXPECT_NE(text.out.find("integrator photon: auto:"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("caustic map: specular surfaces"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("global map: left out: every non-specular surface is black"), std::string::npos) << text.out;
  const auto js = test::run_candela("info " + mirror.string() + " --json");
  ASSERT_EQ(js.exit_code, 0) << js.out;
  const auto j = nlohmann::json::parse(js.out);
  EXPECT_EQ(j["integrator"]["name"], "photon");
  EXPECT_NE(j["integrator"]["reason"].get<std::string>().find("specular"), std::string::npos);
  EXPECT_EQ(j["integrator"]["parameters"]["caustic_map"], "yes");
  EXPECT_EQ(j["integrator"]["parameters"]["global_map"], "no");
  EXPECT_EQ(j["integrator"]["caustic_map"].get<std::string>().rfind("left out", 0), std::string::npos);
  EXPECT_EQ(j["integrator"]["global_map"].get<std::string>().rfind("left out: ", 0), 0u) << j["integrator"].dump(2);

  const std::string cornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";
  const auto ct = test::run_candela("info " + cornell);
  ASSERT_EQ(ct.exit_code, 0) << ct.out;
  EXPECT_NE(ct.out.find("integrator path: auto:"), std::string::npos) << ct.out;
  EXPECT_EQ(ct.out.find("caustic map:"), std::string::npos) << ct.out;
  const auto cj = test::run_candela("info " + cornell + " --json");
  ASSERT_EQ(cj.exit_code, 0) << cj.out;
  const auto c = nlohmann::json::parse(cj.out);
  EXPECT_EQ(c["integrator"]["name"], "path");
  EXPECT_FALSE(c["integrator"].contains("caustic_map"));
}

}  // namespace
}  // namespace candela
