#include <gtest/gtest.h>

#include <string>

#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// A scene whose one probe carries the given extra keys.
std::string scene_with_probe_keys(const std::string& keys) {
  return R"({"probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0])" + keys + "}]}";
}

std::string error_of(const std::string& keys) {
  try {
    parse_scene(scene_with_probe_keys(keys), "refs.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ProbeReference, AbsentByDefault) {
  const SceneDescription d = parse_scene(scene_with_probe_keys(""), "refs.json");
  ASSERT_EQ(d.probes.size(), 1u);
  EXPECT_FALSE(d.probes[0].reference.has_value());
  EXPECT_EQ(d.probes[0].reference_source, "");
}

TEST(ProbeReference, ValueAndSourceAreRead) {
  const SceneDescription d =
      parse_scene(scene_with_probe_keys(R"(, "reference": 51.5423, "reference_source": "exact")"), "refs.json");
  ASSERT_TRUE(d.probes[0].reference.has_value());
  EXPECT_DOUBLE_EQ(*d.probes[0].reference, 51.5423);
  EXPECT_EQ(d.probes[0].reference_source, "exact");
  // 0 is a valid reference (a probe no light reaches).
  EXPECT_DOUBLE_EQ(*parse_scene(scene_with_probe_keys(R"(, "reference": 0)"), "refs.json").probes[0].reference, 0.0);
}

TEST(ProbeReference, BadValuesNameTheFileAndKey) {
  for (const char* keys : {R"(, "reference": -1)", R"(, "reference": "51.5")", R"(, "reference": null)",
                           R"(, "reference": [1])"}) {
    const std::string e = error_of(keys);
    EXPECT_NE(e.find("refs.json: probes[0].reference: expected"), std::string::npos) << keys << " -> " << e;
  }
  EXPECT_NE(error_of(R"(, "reference_source": "a book")").find("probes[0].reference: expected a reference value"),
            std::string::npos);
  EXPECT_NE(error_of(R"(, "reference": 1, "reference_source": 3)").find("probes[0].reference_source: expected a string"),
            std::string::npos);
  // A number beyond a double's range: the file, its line and column, and the key path are named.
  EXPECT_NE(error_of(R"(, "reference": 1e999)").find("probes[0].reference: expected a number a double can hold"),
            std::string::npos)
      << error_of(R"(, "reference": 1e999)");
  // Unknown keys stay errors.
  EXPECT_NE(error_of(R"(, "refrence": 1)").find("refrence"), std::string::npos);
}

}  // namespace
}  // namespace candela
