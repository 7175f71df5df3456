#pragma once
// Reads a scene file (our JSON format, documented in docs/scene-format.md).
// Every error is a SceneError whose message names the file and the key path
// or line and says what was expected.

#include <string>

#include "scenes/scene_description.h"

namespace candela {

SceneDescription load_scene_file(const std::string& path);
// The same from text already in memory (file is used in messages and to resolve relative paths).
SceneDescription parse_scene(const std::string& text, const std::string& file);

}  // namespace candela
