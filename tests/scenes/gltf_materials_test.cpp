#include <gtest/gtest.h>

#include "imaging/scratch_directory.h"
#include "materials/dielectric.h"
#include "scenes/gltf_builder.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

using test::GltfBuilder;
using test::ScratchDirectory;

// KHR_materials_transmission with KHR_materials_ior and KHR_materials_dispersion map to our dielectric:
// the index from the ior, dispersion (20 / Abbe number) through the Cauchy form of the extension's spec.
TEST(GltfMaterials, TransmissionIorAndDispersionMakeADielectric) {
  GltfBuilder g;
  const int pos = g.add_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  g.add_mesh({{"attributes", {{"POSITION", pos}}}, {"material", 0}});
  g.add_mesh({{"attributes", {{"POSITION", pos}}}, {"material", 1}});
  g.add_node({{"mesh", 0}}, true);
  g.add_node({{"mesh", 1}}, true);
  g.doc["materials"] = nlohmann::json::array(
      {{{"name", "crown"},
        {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}},
        {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
                        {"KHR_materials_ior", {{"ior", 1.52}}},
                        {"KHR_materials_dispersion", {{"dispersion", 20.0 / 64.0}}}}}},
       {{"name", "water"},
        {"pbrMetallicRoughness", {{"metallicFactor", 0.0}}},
        {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}}, {"KHR_materials_ior", {{"ior", 1.33}}}}}}});
  ScratchDirectory dir;
  GltfBuilder::write(dir / "glass.gltf", g.gltf_text());
  GltfBuilder::write(dir / "scene.json", R"({"shapes": [{"type": "gltf", "file": "glass.gltf"}]})");
  const SceneDescription d = load_scene_file((dir / "scene.json").string());
  const auto* crown = dynamic_cast<const Dielectric*>(d.materials.at("gltf:glass.gltf:crown").get());
  const auto* water = dynamic_cast<const Dielectric*>(d.materials.at("gltf:glass.gltf:water").get());
  ASSERT_NE(crown, nullptr);
  ASSERT_NE(water, nullptr);
  EXPECT_TRUE(crown->is_dispersive());
  EXPECT_FALSE(water->is_dispersive());
  EXPECT_NEAR(crown->ior()(587.6), 1.52, 1e-3);  // n_d
  EXPECT_NEAR(crown->ior().abbe_number(), 64.0, 0.5);
  EXPECT_NEAR(water->ior()(450.0), 1.33, 1e-12);
  EXPECT_GT(crown->ior()(450.0), crown->ior()(650.0));  // normal dispersion
}

}  // namespace
}  // namespace candela
