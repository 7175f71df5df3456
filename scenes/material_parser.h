#pragma once
// Reads one entry of the scene's "materials" map into a BSDF (keys in
// docs/scene-format.md). Errors are SceneError naming the material's key path.

#include <memory>

#include "materials/bsdf.h"
#include "scenes/json_reader.h"

namespace candela {

std::shared_ptr<const Bsdf> parse_material(JsonObject o);

}  // namespace candela
