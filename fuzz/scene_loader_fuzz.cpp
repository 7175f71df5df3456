// libFuzzer target: the JSON scene reader (scenes/scene_loader.h) on arbitrary
// text. The only accepted failure is a SceneError; anything else escaping, a
// crash or a sanitizer report is a bug. The scene is named as if it lay in
// scenes/, so that the files it references (downlight.ies, glTF fixtures)
// resolve against the repository's own files; nothing is written.

#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scene = candela::parse_scene(text, CANDELA_SOURCE_DIR "/scenes/fuzz-input.json");
    (void)scene;
  } catch (const candela::SceneError&) {
  }
  return 0;
}
