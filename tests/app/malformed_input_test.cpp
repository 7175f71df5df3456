// Every class of malformed input ends the same way: exit code 2, a message
// naming the file (and the key path where there is one), and no output file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/gltf_builder.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("candela_malformed_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Names in dir other than the inputs: what a failed run must not leave (outputs and temporaries).
std::vector<std::string> left_over(const fs::path& dir, const std::vector<std::string>& inputs) {
  std::vector<std::string> extra;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(inputs.begin(), inputs.end(), name) == inputs.end()) extra.push_back(name);
  }
  return extra;
}

// Renders (or measures) scene.json in dir and checks exit 2, the message's names and that nothing was written.
void expect_rejected(const fs::path& dir, const std::vector<std::string>& inputs, const std::vector<std::string>& names,
                     bool measure = false) {
  const fs::path scene = dir / "scene.json";
  const std::string cmd = measure ? "measure " + scene.string() + " --json " + (dir / "out.json").string()
                                  : "render " + scene.string() + " -o " + (dir / "out.exr").string();
  const auto r = test::run_candela(cmd, true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(scene.string()), std::string::npos) << "no scene file named in: " << r.out;
  for (const auto& n : names) EXPECT_NE(r.out.find(n), std::string::npos) << "expected '" << n << "' in: " << r.out;
  EXPECT_EQ(r.out.find("terminate"), std::string::npos) << r.out;
  auto all = inputs;
  all.push_back("scene.json");
  EXPECT_TRUE(left_over(dir, all).empty()) << left_over(dir, all).front();
}

const std::string kCamera = R"("camera": {"position": [0, 1, 3], "look_at": [0, 1, 0], "up": [0, 1, 0], "resolution": [4, 4]})";

TEST(MalformedInput, NumberTooLargeForADouble) {
  const fs::path dir = scratch("overflow");
  write(dir / "scene.json", R"({"camera": {"resolution": [4, 4], "fov": 1e400}})");
  expect_rejected(dir, {}, {"scene.json:1:", "camera.fov", "1e400"});
}

TEST(MalformedInput, NumberTooLargeInANestedKey) {
  const fs::path dir = scratch("overflow_nested");
  write(dir / "scene.json", "{" + kCamera + R"(,
  "lights": [
    {"type": "point", "position": [0, 1, 0], "intensity": 5},
    {"type": "point", "position": [0, 1, -1e400], "intensity": 5}
  ]})");
  expect_rejected(dir, {}, {"scene.json:4:", "lights[1].position[2]", "-1e400"});
  // The same in a probe, through measure.
  write(dir / "scene.json", R"({"lights": [{"type": "point", "position": [0, 1, 0], "intensity": 5}],
  "probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 1e999]}]})");
  expect_rejected(dir, {}, {"scene.json:2:", "probes[0].normal[2]"}, true);
}

TEST(MalformedInput, DegenerateCameras) {
  const fs::path dir = scratch("camera");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"camera": {"position": [1, 2, 3], "look_at": [1, 2, 3], "resolution": [4, 4]}})", "camera.look_at"},
      {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 5, 0], "up": [0, 1, 0], "resolution": [4, 4]}})", "camera.up"},
      {R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, -1], "up": [0, 0, 0], "resolution": [4, 4]}})", "camera.up"},
      {R"({"camera": {"fov": 0, "resolution": [4, 4]}})", "camera.fov"},
      {R"({"camera": {"fov": -30, "resolution": [4, 4]}})", "camera.fov"},
      {R"({"camera": {"position": ["NaN", 0, 0], "resolution": [4, 4]}})", "camera.position[0]"},
      {R"({"camera": {"position": [0, 0, 1e39], "resolution": [4, 4]}})", "camera.position[2]"},
  };
  for (const auto& [scene, key] : cases) {
    SCOPED_TRACE(scene);
    write(dir / "scene.json", scene);
    expect_rejected(dir, {}, {key});
  }
}

// A small valid glTF mesh (one triangle).
test::GltfBuilder triangle() {
  test::GltfBuilder g;
  const int pos = g.add_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int idx = g.add_indices(std::vector<std::uint32_t>{0, 1, 2}, test::GltfBuilder::kUnsignedInt);
  g.add_mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}});
  g.add_node({{"mesh", 0}}, true);
  return g;
}

std::string gltf_scene(const std::string& file) {
  return "{" + kCamera + R"(, "shapes": [{"type": "gltf", "file": ")" + file + R"("}]})";
}

TEST(MalformedInput, TruncatedGltfAndGlb) {
  const fs::path dir = scratch("gltf");
  const test::GltfBuilder g = triangle();
  // The valid files load (so that what follows tests the truncation, not the model).
  write(dir / "model.gltf", g.gltf_text());
  write(dir / "scene.json", gltf_scene("model.gltf"));
  ASSERT_EQ(test::run_candela("info " + (dir / "scene.json").string()).exit_code, 0);
  write(dir / "model.glb", g.glb_bytes());
  write(dir / "scene.json", gltf_scene("model.glb"));
  ASSERT_EQ(test::run_candela("info " + (dir / "scene.json").string()).exit_code, 0);

  const std::string text = g.gltf_text(), bytes = g.glb_bytes();
  for (const double fraction : {0.5, 0.9}) {
    SCOPED_TRACE(fraction);
    write(dir / "model.gltf", text.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(text.size()))));
    write(dir / "scene.json", gltf_scene("model.gltf"));
    expect_rejected(dir, {"model.gltf", "model.glb"}, {"shapes[0]", "model.gltf"});
    write(dir / "model.glb", bytes.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(bytes.size()))));
    write(dir / "scene.json", gltf_scene("model.glb"));
    expect_rejected(dir, {"model.gltf", "model.glb"}, {"shapes[0]", "model.glb"});
  }
}

TEST(MalformedInput, RandomBytesAsGlb) {
  const fs::path dir = scratch("glb_random");
  std::mt19937 random(20261217);
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE(trial);
    std::string bytes(static_cast<std::size_t>(64 + 256 * trial), '\0');
    for (auto& b : bytes) b = static_cast<char>(random() & 0xff);
    if (trial >= 2) bytes.replace(0, 4, "glTF");  // past the magic number, into the header and chunks
    write(dir / "noise.glb", bytes);
    write(dir / "scene.json", gltf_scene("noise.glb"));
    expect_rejected(dir, {"noise.glb"}, {"shapes[0]", "noise.glb"});
  }
}

std::string goniometric_scene(const std::string& file) {
  return "{" + kCamera + R"(, "lights": [{"type": "goniometric", "file": ")" + file +
         R"(", "position": [0, 2, 0]}]})";
}

std::string replace_first(std::string text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  if (at != std::string::npos) text.replace(at, what.size(), with);
  return text;
}

TEST(MalformedInput, IesWithNaNOrATruncatedTable) {
  const fs::path dir = scratch("ies");
  const std::string ies = read(fs::path(CANDELA_SOURCE_DIR) / "scenes" / "downlight.ies");
  ASSERT_NE(ies.find("795.438"), std::string::npos);
  write(dir / "lamp.ies", ies);
  write(dir / "scene.json", goniometric_scene("lamp.ies"));
  ASSERT_EQ(test::run_candela("info " + (dir / "scene.json").string()).exit_code, 0);  // the valid file loads

  write(dir / "lamp.ies", replace_first(ies, "795.438", "nan"));
  expect_rejected(dir, {"lamp.ies"}, {"lights[0].file", "lamp.ies"});
  // The table cut after its fourth candela value.
  write(dir / "lamp.ies", ies.substr(0, ies.find("759.461")));
  expect_rejected(dir, {"lamp.ies"}, {"lights[0].file", "lamp.ies"});
}

// A valid EULUMDAT file: rotationally symmetric (Isym 1), 7 gamma angles, 100 cd/klm everywhere.
std::string ldt_text() {
  std::ostringstream o;
  o << "Candela test data\n1\n1\n1\n0\n7\n30\n";                     // 1-7: Ityp, Isym, Mc, Dc, Ng, Dg
  o << "R-1\nTest luminaire\nL-1\ntest.ldt\n2026 / tests\n";         // 8-12
  o << "600\n600\n80\n580\n580\n0\n0\n0\n0\n";                       // 13-21
  o << "100\n85\n1\n0\n1\n";                                         // 22-26
  o << "1\nLED 840\n1000\n4000 K\n80\n35.5\n";                       // 26a-f
  for (int k = 0; k < 10; ++k) o << 0.5 + 0.05 * k << "\n";          // 27: utilisation factors
  o << "0\n";                                                        // C angles
  for (int k = 0; k < 7; ++k) o << 30 * k << "\n";                   // gamma angles
  for (int k = 0; k < 7; ++k) o << (k == 3 ? "100.5" : "100") << "\n";  // cd/klm
  return o.str();
}

TEST(MalformedInput, LdtWithNaNOrTruncated) {
  const fs::path dir = scratch("ldt");
  const std::string ldt = ldt_text();
  write(dir / "lamp.ldt", ldt);
  write(dir / "scene.json", goniometric_scene("lamp.ldt"));
  const auto valid = test::run_candela("info " + (dir / "scene.json").string(), true);
  ASSERT_EQ(valid.exit_code, 0) << valid.out;  // the valid file loads

  write(dir / "lamp.ldt", replace_first(ldt, "100.5", "nan"));
  expect_rejected(dir, {"lamp.ldt"}, {"lights[0].file", "lamp.ldt"});
  write(dir / "lamp.ldt", ldt.substr(0, ldt.find("100.5")));
  expect_rejected(dir, {"lamp.ldt"}, {"lights[0].file", "lamp.ldt"});
}

}  // namespace
}  // namespace candela
