// The scene hash that split-run parts must share covers every file the scene
// reads: the scene file, the files it names, and the files those name in turn
// (a .gltf's buffer and image), so a part rendered after one of them changed
// cannot be merged with the others.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/part_option.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(SceneContentHash, FollowsAGltfToItsBufferAndImage) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_scene_hash";
  fs::create_directories(dir / "model");
  write(dir / "scene.json", R"({"shapes": [{"type": "gltf", "file": "model/box.gltf"}]})");
  write(dir / "model" / "box.gltf",
        R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "box.bin", "byteLength": 4}],
            "images": [{"uri": "wood.png"}]})");
  write(dir / "model" / "box.bin", "abcd");
  write(dir / "model" / "wood.png", "png1");
  const std::string scene = (dir / "scene.json").string();
  const std::string h0 = scene_content_hash(scene, "");
  EXPECT_EQ(h0.size(), 16u);
  EXPECT_EQ(scene_content_hash(scene, ""), h0);  // deterministic

  write(dir / "model" / "box.bin", "abce");  // the buffer, named only by the .gltf
  const std::string h1 = scene_content_hash(scene, "");
  EXPECT_NE(h1, h0);
  write(dir / "model" / "wood.png", "png2");  // the texture image
  const std::string h2 = scene_content_hash(scene, "");
  EXPECT_NE(h2, h1);
  write(dir / "model" / "box.bin", "abcd");
  write(dir / "model" / "wood.png", "png1");
  EXPECT_EQ(scene_content_hash(scene, ""), h0);  // the same files, the same hash

  // A .gltf rendered directly is followed the same way.
  const std::string gltf = (dir / "model" / "box.gltf").string();
  const std::string g0 = scene_content_hash(gltf, "");
  write(dir / "model" / "box.bin", "abcf");
  EXPECT_NE(scene_content_hash(gltf, ""), g0);
}

// 64-bit FNV-1a in hex, as part_option.h documents the hash: written out here so the test can tell what was hashed.
std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TEST(SceneContentHash, AFileNamedTwiceOrInACycleIsHashedOnce) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_scene_hash_cycle";
  fs::create_directories(dir);
  // a.json names b.json twice, and b.json names a.json back: the walk ends, and each file counts once.
  const std::string a = R"({"next": "b.json", "again": "b.json"})", b = R"({"next": "a.json"})";
  write(dir / "a.json", a);
  write(dir / "b.json", b);
  const std::string h = scene_content_hash((dir / "a.json").string(), "");
  // The scene's bytes, then each named file once: its name as written, then its bytes. Hashing b.json a
  // second time, or a.json again through the cycle, would give another value.
  EXPECT_EQ(h, fnv1a_hex(a + "\nb.json\n" + b));
  EXPECT_NE(h, fnv1a_hex(a + "\nb.json\n" + b + "\nb.json\n" + b));
  write(dir / "b.json", R"({"next": "a.json", "x": 1})");
  EXPECT_NE(scene_content_hash((dir / "a.json").string(), ""), h);
}

}  // namespace
}  // namespace candela
