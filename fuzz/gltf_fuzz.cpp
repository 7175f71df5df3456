// libFuzzer target: the glTF importer (scenes/gltf_loader.h, tinygltf plus
// our accessor, topology, material and light reading) on arbitrary bytes,
// taken as a .glb when they start with "glTF" and as .gltf JSON otherwise.
// The only accepted failure is a SceneError.

#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_input_file.h"
#include "scenes/gltf_loader.h"
#include "scenes/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static candela::fuzz::FuzzInputFile file("input.gltf");
  candela::GltfSource source;
  source.path = file.write(data, size).string();
  source.name = "input.gltf";
  source.key_path = "shapes[0]";
  candela::SceneDescription scene;
  scene.file = "fuzz.json";
  try {
    candela::import_gltf(source, scene);
  } catch (const candela::SceneError&) {
  }
  return 0;
}
