#include "scenes/material_parser.h"

#include <gtest/gtest.h>

#include "scenes/scene_error.h"

namespace candela {
namespace {

std::shared_ptr<const Bsdf> parse(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  return parse_material(JsonObject(j, "materials.m", "scene.json"));
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(MaterialParser, EveryTypeOfTheFormat) {
  for (const char* m : {
           R"({"type": "lambert", "reflectance": {"rgb": [0.5, 0.2, 0.1]}})",
           R"({"type": "mirror"})",
           R"({"type": "phong", "kd": 0.2, "ks": 0.3, "exponent": 10})",
           R"({"type": "blinn_phong", "kd": 0.2, "ks": 0.3, "exponent": 10, "normalized": false})",
           R"({"type": "modified_phong", "kd": 0.2, "ks": 0.3, "exponent": 10})",
           R"({"type": "modified_blinn_phong", "kd": 0.2, "ks": 0.3, "exponent": 10})",
           R"({"type": "ward", "kd": 0.2, "ks": 0.3, "alpha": 0.2})",
           R"({"type": "ward", "kd": 0.2, "ks": 0.3, "alpha": [0.1, 0.4]})",
           R"({"type": "lafortune", "kd": 0.2, "lobes": [{"C": [-1, -1, 1], "n": 20, "ks": 0.5}]})",
           R"({"type": "dielectric", "ior": 1.5})",
           R"({"type": "dielectric", "ior": "BK7"})",
           R"({"type": "dielectric", "ior": "fused silica"})",
           R"({"type": "dielectric", "ior": {"cauchy": [1.5, 0.004]}})",
           R"({"type": "dielectric", "ior": {"sellmeier": {"B": [1.03961212, 0.231792344, 1.01046945], "C": [0.00600069867, 0.0200179144, 103.560653]}}})",
           R"({"type": "conductor", "metal": "Au"})",
           R"({"type": "conductor", "metal": "Al", "roughness": 0.3, "distribution": "beckmann"})",
           R"({"type": "conductor", "eta": 0.2, "k": 3.0})",
           R"({"type": "cook_torrance", "roughness": 0.4, "ior": 1.5, "kd": 0.5})",
           R"({"type": "cook_torrance", "roughness": 0.4, "distribution": "beckmann", "metal": "Cu"})"}) {
    std::shared_ptr<const Bsdf> b;
    EXPECT_NO_THROW(b = parse(m)) << m << ": " << error_of(m);
    if (b) {
      EXPECT_FALSE(b->describe().empty());
    }
  }
  EXPECT_NE(parse(R"({"type": "phong", "kd": 0.2, "ks": 0.3, "exponent": 10})")->describe().find("not reciprocal"),
            std::string::npos);
}

TEST(MaterialParser, BadParametersNameTheMaterial) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"type": "modified_phong", "kd": 0.6, "ks": 0.6, "exponent": 10})", "materials.m"},
      {R"({"type": "modified_phong", "kd": 0.2, "ks": 0.3, "exponent": -1})", "materials.m.exponent"},
      {R"({"type": "ward", "kd": 0.2, "ks": 0.3, "alpha": [0.1]})", "materials.m.alpha"},
      {R"({"type": "conductor", "metal": "Pt"})", "materials.m.metal"},
      {R"({"type": "dielectric", "ior": "crown"})", "materials.m.ior"},
      {R"({"type": "dielectric", "ior": -1.5})", "materials.m.ior"},
      {R"({"type": "cook_torrance", "roughness": 0.4, "distribution": "phong", "ior": 1.5})", "materials.m.distribution"},
      {R"({"type": "cook_torrance", "roughness": 0.4})", "materials.m"},
      {R"({"type": "cook_torrance", "roughness": 0, "ior": 1.5})", "materials.m.roughness"},
      {R"({"type": "lambert", "reflectance": 0.5, "colour": 1})", "materials.m.colour"},
      {R"({"type": "velvet"})", "materials.m.type"},
  };
  for (const auto& [text, key] : cases) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("scene.json: " + key), std::string::npos) << text << " -> " << e;
  }
}

}  // namespace
}  // namespace candela
