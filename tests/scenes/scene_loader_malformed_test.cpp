// Malformed scene text found while writing the scene loader's fuzz target (by
// reading the code; fuzz/scene_loader_fuzz reproduces it as an uncaught
// exception): each must give a SceneError naming the file and where, never
// another exception.

#include <gtest/gtest.h>

#include <string>

#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_scene(text, "bad.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneLoaderMalformed, NumberBeyondTheRangeOfADoubleIsASceneError) {
  // nlohmann::json throws out_of_range (not parse_error) for this; it used to
  // escape parse_scene and end the CLI with an internal error.
  EXPECT_EQ(error_of("{\n  \"description\": 1e400}"),
            "bad.json:2:18: description: expected a number a double can hold (magnitude below 1.8e308), got 1e400");
  EXPECT_EQ(error_of("{\"camera\": {\"fov\": -2E+999}}"),
            "bad.json:1:20: camera.fov: expected a number a double can hold (magnitude below 1.8e308), got -2E+999");
}

TEST(SceneLoaderMalformed, LargestDoubleIsStillReadAndRangeChecked) {
  // 1.7e308 parses; the key's own range check then rejects it.
  const std::string m = error_of("{\"camera\": {\"fov\": 1.7e308}}");
  EXPECT_NE(m.find("bad.json: camera.fov: expected"), std::string::npos) << m;
}

}  // namespace
}  // namespace candela
