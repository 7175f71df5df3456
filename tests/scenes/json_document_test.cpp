#include "scenes/json_document.h"

#include <gtest/gtest.h>

#include <string>

#include "scenes/scene_error.h"

namespace candela {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)parse_json_document(text, "scene.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonDocument, ValidTextParses) {
  const auto j = parse_json_document(R"({"a": [1, 2.5e300, -1e-320], "b": {"c": 1.7976931348623157e308}})", "x.json");
  EXPECT_EQ(j["a"][0], 1);
  EXPECT_DOUBLE_EQ(j["a"][1].get<double>(), 2.5e300);
  EXPECT_DOUBLE_EQ(j["b"]["c"].get<double>(), 1.7976931348623157e308);
}

// A number no double holds names its file, the line and column where it starts, its key path and its text.
TEST(JsonDocument, OverflowNamesLineColumnAndKeyPath) {
  EXPECT_EQ(error_of(R"({"fov": 1e400})"),
            "scene.json:1:9: fov: expected a number a double can hold (magnitude below 1.8e308), got 1e400");
  EXPECT_EQ(error_of("{\"camera\": {\n  \"position\": [0, -2e308, 0]}}"),
            "scene.json:2:19: camera.position[1]: expected a number a double can hold (magnitude below 1.8e308), got "
            "-2e308");
  // Deeper: arrays of objects of arrays, after earlier siblings.
  const std::string m = error_of(R"({"a": 1, "lights": [{"p": [1, 2]}, {"q": {"r": [[0], [1, 2, 1E999]]}}]})");
  EXPECT_NE(m.find(": lights[1].q.r[1][2]: "), std::string::npos) << m;
  EXPECT_NE(m.find("got 1E999"), std::string::npos) << m;
  EXPECT_EQ(m.rfind("scene.json:1:", 0), 0u) << m;
  // An integer too large for 64 bits is a double (1e20), not an error; a top-level overflow has no key.
  EXPECT_EQ(error_of(R"({"seed": 99999999999999999999})"), "(no error)");
  EXPECT_EQ(error_of("1e999"), "scene.json:1:1: (top level): expected a number a double can hold (magnitude below "
                               "1.8e308), got 1e999");
}

TEST(JsonDocument, SyntaxErrorNamesLineAndColumn) {
  const std::string m = error_of("{\n  \"camera\": ");
  EXPECT_EQ(m.rfind("scene.json:2:13: JSON syntax error: ", 0), 0u) << m;
  EXPECT_NE(m.find("unexpected end of input"), std::string::npos) << m;
}

}  // namespace
}  // namespace candela
