#pragma once
// The glTF model the scene and integrator tests load, and the same scene
// written in Candela's JSON format.
//
//  * nodes[0] (matrix: translate y + 0.25) has the child nodes[1] "floor"
//    (TRS: translate (-1.5, 0.25, 1), rotate 90 deg about +Y, scale (2, 1, 3))
//    with the unit square [0, 1]^2 of the XZ plane: in the world the floor is
//    x in [-1.5, 1.5], z in [-1, 1] at y = 0.5, facing +Y. Material 0 "clay":
//    baseColorFactor (0.8, 0.5, 0.3), metallic 0 -> Lambert. Indices UNSIGNED_BYTE.
//  * nodes[2] "lamp" (translate (0.6, 0.51, 0.2)): a 0.4 m square facing +Y,
//    material 1 "lamp": base (0.1, 0.1, 0.1), metallic 1, roughness 0.05 ->
//    mirror; emissiveFactor (1, 0.9, 0.7) x emissiveStrength 20. Indices UNSIGNED_SHORT.
//  * nodes[3] "bulb" (translate (0.3, 2, 0.2)): KHR_lights_punctual point light,
//    60 cd, white.

#include <cmath>
#include <string>

#include "scenes/gltf_builder.h"

namespace candela::test {

inline GltfBuilder reference_model() {
  using nlohmann::json;
  GltfBuilder g;
  const std::vector<float> square{0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1};
  const std::vector<float> up{0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  const std::vector<float> uv{0, 0, 1, 0, 1, 1, 0, 1};
  const int floor_pos = g.add_floats(square, "VEC3");
  const int floor_nor = g.add_floats(up, "VEC3");
  const int floor_uv = g.add_floats(uv, "VEC2");
  const int floor_idx = g.add_indices(std::vector<std::uint8_t>{0, 2, 1, 0, 3, 2}, GltfBuilder::kUnsignedByte);
  std::vector<float> small;
  for (float v : square) small.push_back(0.4f * v);
  const int lamp_pos = g.add_floats(small, "VEC3");
  const int lamp_idx = g.add_indices(std::vector<std::uint16_t>{0, 2, 1, 0, 3, 2}, GltfBuilder::kUnsignedShort);
  g.add_mesh({{"attributes", {{"POSITION", floor_pos}, {"NORMAL", floor_nor}, {"TEXCOORD_0", floor_uv}}},
              {"indices", floor_idx},
              {"material", 0}});
  g.add_mesh({{"attributes", {{"POSITION", lamp_pos}}}, {"indices", lamp_idx}, {"material", 1}});
  const double h = std::sqrt(0.5);
  g.add_node({{"name", "parent"}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.25, 0, 1}}, {"children", {1}}}, true);
  g.add_node({{"name", "floor"},
              {"mesh", 0},
              {"translation", {-1.5, 0.25, 1.0}},
              {"rotation", {0.0, h, 0.0, h}},
              {"scale", {2.0, 1.0, 3.0}}},
             false);
  g.add_node({{"name", "lamp"}, {"mesh", 1}, {"translation", {0.6, 0.51, 0.2}}}, true);
  g.add_node({{"name", "bulb"}, {"translation", {0.3, 2.0, 0.2}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
             true);
  g.doc["materials"] = json::array(
      {{{"name", "clay"},
        {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.5, 0.3, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.7}}}},
       {{"name", "lamp"},
        {"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.1, 0.1, 1.0}}, {"metallicFactor", 1.0}, {"roughnessFactor", 0.05}}},
        {"emissiveFactor", {1.0, 0.9, 0.7}},
        {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 20.0}}}}}}});
  g.doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
  g.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"intensity", 60.0}, {"color", {1, 1, 1}}}}}}}};
  return g;
}

inline const char* reference_camera_json() {
  return R"("camera": {"position": [0, 3, 0], "look_at": [0, 0.5, 0], "up": [0, 0, -1], "fov": 50, "resolution": [8, 8]})";
}

// The same scene in the JSON format; lamp_luminance = 20 * Y(1, 0.9, 0.7).
inline std::string reference_scene_json(double lamp_luminance) {
  return std::string("{") + reference_camera_json() + R"(,
    "materials": {"clay": {"type": "lambert", "reflectance": {"rgb": [0.8, 0.5, 0.3]}},
                  "lamp": {"type": "mirror", "reflectance": {"rgb": [0.1, 0.1, 0.1]}}},
    "shapes": [{"type": "rectangle", "corner": [-1.5, 0.5, -1], "edge1": [0, 0, 2], "edge2": [3, 0, 0], "material": "clay"},
               {"type": "rectangle", "corner": [0.6, 0.51, 0.2], "edge1": [0, 0, 0.4], "edge2": [0.4, 0, 0], "material": "lamp",
                "emission": {"spectrum": {"rgb": [1, 0.9, 0.7]}, "luminance": )" +
         std::to_string(lamp_luminance) + R"(}}],
    "lights": [{"type": "point", "position": [0.3, 2, 0.2], "spectrum": "D65", "intensity": 60}]
  })";
}

}  // namespace candela::test
