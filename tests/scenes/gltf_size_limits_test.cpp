// Malformed size fields in glTF files must give a SceneError naming the
// accessor, not an allocation decided by the count alone (found while
// preparing the fuzz targets in fuzz/: a 300-byte file asked for 48 GiB).

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scenes/scene_file_test_support.h"

namespace candela {
namespace {

using test::error_of;
using test::gltf_scene;
using test::GltfBuilder;
using test::ScratchDirectory;

// One triangle whose POSITION accessor is given by `positions`.
std::string error_with_positions(const nlohmann::json& positions) {
  GltfBuilder g;
  g.doc["accessors"].push_back(positions);
  const int idx = g.add_indices(std::vector<std::uint16_t>{0, 1, 2}, GltfBuilder::kUnsignedShort);
  g.add_mesh({{"attributes", {{"POSITION", 0}}}, {"indices", idx}});
  g.add_node({{"mesh", 0}}, true);
  ScratchDirectory dir;
  GltfBuilder::write(dir / "huge.gltf", g.gltf_text());
  return error_of(dir, gltf_scene("huge.gltf"));
}

TEST(GltfSizeLimits, HugeCountWithoutBufferViewIsAnErrorNotAnAllocation) {
  // 2^31 - 2 VEC3 elements of zeros would be 48 GiB of doubles.
  const std::string m = error_with_positions({{"componentType", 5126}, {"count", 2147483646}, {"type", "VEC3"}});
  EXPECT_NE(m.find("huge.gltf"), std::string::npos) << m;
  EXPECT_NE(m.find("accessors[0]"), std::string::npos) << m;
  EXPECT_NE(m.find("count 2147483646 is too large for an accessor without a bufferView (at most 16777216 elements)"),
            std::string::npos)
      << m;
}

TEST(GltfSizeLimits, HugeCountOverATinyBufferViewIsCheckedBeforeAllocating) {
  // A 36-byte view claimed to hold 2^31 - 2 elements: the overrun is reported
  // (before, the 48 GiB of values were allocated first).
  GltfBuilder g;
  const std::vector<float> p{0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int view = g.add_view(p.data(), p.size() * sizeof(float));
  g.add_accessor(view, GltfBuilder::kFloat, 2147483646, "VEC3");
  const int idx = g.add_indices(std::vector<std::uint16_t>{0, 1, 2}, GltfBuilder::kUnsignedShort);
  g.add_mesh({{"attributes", {{"POSITION", 0}}}, {"indices", idx}});
  g.add_node({{"mesh", 0}}, true);
  ScratchDirectory dir;
  GltfBuilder::write(dir / "huge.gltf", g.gltf_text());
  const std::string m = error_of(dir, gltf_scene("huge.gltf"));
  EXPECT_NE(m.find("accessors[0]"), std::string::npos) << m;
  EXPECT_NE(m.find("2147483646 elements from byte 0 need 25769803752 bytes, beyond the 36 of bufferViews[0]"),
            std::string::npos)
      << m;
}

TEST(GltfSizeLimits, ModerateCountWithoutBufferViewStillReadsAsZeros) {
  // Below the cap an accessor without a bufferView is zeros (glTF 2.0 3.6.2.3):
  // three coincident vertices load, as a degenerate triangle.
  const std::string m = error_with_positions({{"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  EXPECT_EQ(m.find("too large"), std::string::npos) << m;
}

}  // namespace
}  // namespace candela
