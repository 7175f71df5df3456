#pragma once
// Loading scene files written by a test (the glTF tests): the scene JSON goes
// to scene.json in a scratch directory, next to the files it names.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "imaging/scratch_directory.h"
#include "scenes/gltf_builder.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela::test {

// {"shapes": [shape_json]}.
inline std::string scene_with(const std::string& shape_json) { return R"({"shapes": [)" + shape_json + "]}"; }

// A scene of the one glTF file, as the scene names it.
inline std::string gltf_scene(const std::string& file) { return scene_with(R"({"type": "gltf", "file": ")" + file + R"("})"); }

inline SceneDescription load(const ScratchDirectory& dir, const std::string& scene_json) {
  const auto path = dir / "scene.json";
  GltfBuilder::write(path, scene_json);
  return load_scene_file(path.string());
}

// The SceneError's message, or "(no error)".
inline std::string error_of(const ScratchDirectory& dir, const std::string& scene_json) {
  try {
    load(dir, scene_json);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

inline bool contains(const std::vector<std::string>& warnings, const std::string& text) {
  for (const auto& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace candela::test
