#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "integrators/unsampled_light_check.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

struct Checked {
  SceneDescription description;
  std::unique_ptr<Scene> scene;
  UnsampledLightReport report;
  double ms = 0.0;
};

Checked check(const std::string& json, UnsampledLightCheckSettings settings = {}) {
  Checked c;
  c.description = parse_scene(json, "unsampled.json");
  c.scene = Scene::build(c.description);
  const auto start = std::chrono::steady_clock::now();
  c.report = check_unsampled_light(*c.scene, c.description.probes, settings);
  c.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t i = 0; i < c.description.probes.size(); ++i) {
    std::printf("%-12s %llu particles reached it\n", c.description.probes[i].name.c_str(),
                static_cast<unsigned long long>(c.report.probe_photons[i]));
    for (const auto& w : c.report.probe_warnings[i]) std::printf("  %s\n", w.c_str());
  }
  for (const auto& w : c.report.image_warnings) std::printf("image: %s\n", w.c_str());
  std::printf("%llu particles traced, %llu landed, radius %g m, %.2f ms\n",
              static_cast<unsigned long long>(c.report.photons_traced),
              static_cast<unsigned long long>(c.report.photons_landed), c.report.radius, c.ms);
  return c;
}

// A point light of 1000 cd 2 m above a 10 m mirror floor; a black plate 1 m above the mirror, offset by 1 m, with
// a probe under it facing down (it sees the mirror image of the light only) and one on top facing up (direct light
// only: the mirror light arrives from behind). A luminance probe looks at the mirror toward the light's image.
const char* kMirrorFloor = R"({
  "materials": {"chrome": {"type": "mirror"}, "black": {"type": "lambert", "reflectance": 0}},
  "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "chrome"},
             {"type": "rectangle", "corner": [0.8, 1, 0.2], "edge1": [0.4, 0, 0], "edge2": [0, 0, -0.4], "material": "black"}],
  "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
  "probes": [{"name": "down", "type": "illuminance", "position": [1, 1, 0], "normal": [0, -1, 0]},
             {"name": "up", "type": "illuminance", "position": [1, 1, 0], "normal": [0, 1, 0]},
             {"name": "image", "type": "luminance", "position": [-2, 1, 0], "direction": [0.5547002, -0.8320503, 0],
              "aperture": 2},
             {"name": "away", "type": "luminance", "position": [-2, 1, 0], "direction": [-0.5547002, -0.8320503, 0],
              "aperture": 2}]
})";

TEST(UnsampledLightCheck, PointLightAboveAMirrorWarnsOnlyTheProbeFacingTheMirror) {
  const Checked c = check(kMirrorFloor);
  const auto& r = c.report;
  EXPECT_EQ(r.photons_traced, 65536u);
  EXPECT_NEAR(r.radius, 0.2f, 1e-6f);  // 2 % of the 10 m mirror
  ASSERT_EQ(r.probe_warnings[0].size(), 1u);
  EXPECT_NE(r.probe_warnings[0][0].find("point light #0"), std::string::npos) << r.probe_warnings[0][0];
  EXPECT_NE(r.probe_warnings[0][0].find("(mirror)"), std::string::npos) << r.probe_warnings[0][0];
  EXPECT_NE(r.probe_warnings[0][0].find("--integrator photon"), std::string::npos);
  // About 65536 (pi 0.2^2 cos / d^2) / (4 pi) particles from the image at distance sqrt(10), cos 3 / sqrt(10): ~62.
  EXPECT_GT(r.probe_photons[0], 30u);
  EXPECT_LT(r.probe_photons[0], 120u);
  EXPECT_TRUE(r.probe_warnings[1].empty()) << r.probe_warnings[1][0];
  EXPECT_EQ(r.probe_photons[1], 0u);
  // The probe looking at the light's mirror image sees it; the one looking away sees only the mirror's
  // reflection of empty space (and the black plate's landings are out of its cone).
  ASSERT_FALSE(r.probe_warnings[2].empty());
  EXPECT_NE(r.probe_warnings[2][0].find("viewing cone"), std::string::npos) << r.probe_warnings[2][0];
  EXPECT_TRUE(r.probe_warnings[3].empty()) << r.probe_warnings[3][0];
  // The black plate is landed on: an image would miss that (black) caustic.
  ASSERT_EQ(r.image_warnings.size(), 1u);
  EXPECT_NE(r.image_warnings[0].find("lambert"), std::string::npos) << r.image_warnings[0];
}

// The same probe facing down with a black shield 5 cm under it (inside the 0.2 m radius): the mirror light lands on
// the shield, and the probe is not warned about it.
TEST(UnsampledLightCheck, ShieldJustInFrontOfTheProbeStopsTheMirrorLight) {
  const Checked c = check(R"({
    "materials": {"chrome": {"type": "mirror"}, "black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "chrome"},
               {"type": "rectangle", "corner": [0.7, 0.95, 0.3], "edge1": [0.6, 0, 0], "edge2": [0, 0, -0.6], "material": "black"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "shielded", "type": "illuminance", "position": [1, 1, 0], "normal": [0, -1, 0]}]
  })");
  EXPECT_TRUE(c.report.probe_warnings[0].empty()) << c.report.probe_warnings[0][0];
  EXPECT_EQ(c.report.image_warnings.size(), 1u);  // the shield is lit through the mirror
}

TEST(UnsampledLightCheck, SameSeedSameReport) {
  const Checked a = check(kMirrorFloor, {.seed = 7}), b = check(kMirrorFloor, {.seed = 7});
  EXPECT_EQ(a.report.probe_warnings, b.report.probe_warnings);
  EXPECT_EQ(a.report.probe_photons, b.report.probe_photons);
  EXPECT_EQ(a.report.probe_points_reached, b.report.probe_points_reached);
  EXPECT_EQ(a.report.image_warnings, b.report.image_warnings);
  EXPECT_EQ(a.report.photons_landed, b.report.photons_landed);
  const Checked other = check(kMirrorFloor, {.seed = 8});
  EXPECT_NE(a.report.photons_landed, other.report.photons_landed);  // the seed matters
}

// A point light 1 m above a glass slab (two faces 1 cm apart), the probe 1 m under it facing up. A small mirror far to
// the side above the light (what it reflects goes down and away) keeps a specular surface in the scene when the slab is Lambertian.
std::string pane_scene(const char* pane_material) {
  return std::string(R"({
    "materials": {"glass": {"type": "dielectric", "ior": 1.5}, "white": {"type": "lambert", "reflectance": 0.8},
                  "chrome": {"type": "mirror"}},
    "shapes": [{"type": "rectangle", "corner": [-1, 1, 1], "edge1": [2, 0, 0], "edge2": [0, 0, -2], "material": ")") +
         pane_material + R"("},
               {"type": "rectangle", "corner": [-1, 0.99, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2], "material": ")" +
         pane_material + R"("},
               {"type": "rectangle", "corner": [4, 3, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "chrome"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "under", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })";
}

TEST(UnsampledLightCheck, PointLightBehindGlassWarns) {
  const Checked glass = check(pane_scene("glass"));
  ASSERT_EQ(glass.report.probe_warnings[0].size(), 1u);
  EXPECT_NE(glass.report.probe_warnings[0][0].find("dielectric"), std::string::npos) << glass.report.probe_warnings[0][0];
  EXPECT_GT(glass.report.probe_photons[0], 20u);
}

// A directional light without angular diameter is a delta light too; its particles start on a disk (sample_le).
TEST(UnsampledLightCheck, SunWithoutDiameterBehindGlassWarns) {
  std::string json = pane_scene("glass");
  const std::string point = R"({"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000})";
  json.replace(json.find(point), point.size(),
               R"({"type": "directional", "direction": [0, -1, 0], "spectrum": "D65", "illuminance": 100000})");
  const Checked c = check(json);
  ASSERT_EQ(c.report.probe_warnings[0].size(), 1u);
  EXPECT_NE(c.report.probe_warnings[0][0].find("directional light #0"), std::string::npos) << c.report.probe_warnings[0][0];
  EXPECT_GT(c.report.probe_photons[0], 20u);
}

// A 0.4 m mirror on the floor under a point light throws a 1 m caustic on a white ceiling 3 m up. A luminance probe
// looking at it may see that light; one looking at the ceiling beside it does not.
TEST(UnsampledLightCheck, LuminanceProbeLookingAtACausticMaySeeIt) {
  const Checked c = check(R"({
    "materials": {"chrome": {"type": "mirror"}, "white": {"type": "lambert", "reflectance": 0.8}},
    "shapes": [{"type": "rectangle", "corner": [-0.2, 0, 0.2], "edge1": [0.4, 0, 0], "edge2": [0, 0, -0.4], "material": "chrome"},
               {"type": "rectangle", "corner": [-5, 3, -5], "edge1": [10, 0, 0], "edge2": [0, 0, 10], "material": "white"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "caustic", "type": "luminance", "position": [2, 1, 0], "direction": [-0.70710678, 0.70710678, 0],
                "aperture": 1},
               {"name": "beside", "type": "luminance", "position": [2, 1, 0], "direction": [0.4472136, 0.8944272, 0],
                "aperture": 1}]
  })");
  ASSERT_EQ(c.report.probe_warnings[0].size(), 1u);
  EXPECT_NE(c.report.probe_warnings[0][0].find("may see"), std::string::npos) << c.report.probe_warnings[0][0];
  EXPECT_GT(c.report.probe_photons[0], 10u);
  EXPECT_TRUE(c.report.probe_warnings[1].empty()) << c.report.probe_warnings[1][0];
  ASSERT_EQ(c.report.image_warnings.size(), 1u);
}

TEST(UnsampledLightCheck, PointLightBehindALambertPlateOrWithoutSpecularSurfacesDoesNotWarn) {
  const Checked plate = check(pane_scene("white"));
  EXPECT_EQ(plate.report.photons_traced, 65536u);  // the side mirror makes the check run
  EXPECT_TRUE(plate.report.probe_warnings[0].empty()) << plate.report.probe_warnings[0][0];
  EXPECT_EQ(plate.report.probe_photons[0], 0u);
  EXPECT_TRUE(plate.report.image_warnings.empty());  // what the side mirror reflects escapes

  const Checked none = check(R"({
    "materials": {"white": {"type": "lambert", "reflectance": 0.8}},
    "shapes": [{"type": "rectangle", "corner": [-1, 1, 1], "edge1": [2, 0, 0], "edge2": [0, 0, -2], "material": "white"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "under", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })");
  EXPECT_EQ(none.report.photons_traced, 0u);
  EXPECT_TRUE(none.report.probe_warnings[0].empty());
}

TEST(UnsampledLightCheck, AreaLightAboveAMirrorDoesNotWarn) {
  const Checked c = check(R"({
    "materials": {"chrome": {"type": "mirror"}, "black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "chrome"},
               {"type": "rectangle", "corner": [-0.1, 2, -0.1], "edge1": [0.2, 0, 0], "edge2": [0, 0, 0.2],
                "emission": {"spectrum": "D65", "luminance": 10000}}],
    "probes": [{"name": "down", "type": "illuminance", "position": [1, 1, 0], "normal": [0, -1, 0]}]
  })");
  EXPECT_EQ(c.report.photons_traced, 0u);
  EXPECT_TRUE(c.report.probe_warnings[0].empty());
  EXPECT_TRUE(c.report.image_warnings.empty());
}

// A 0.4 m mirror under a point light 2 m up reflects a beam 0.6 m wide at 1 m; a 12 x 12 grid of 0.5 m cells over
// 6 m x 6 m at that height has its four central points (x, z = +-0.25) in it and no other.
TEST(UnsampledLightCheck, GridWarnsOnlyForItsPointsInTheBeam) {
  const Checked c = check(R"({
    "materials": {"chrome": {"type": "mirror"}},
    "shapes": [{"type": "rectangle", "corner": [-0.2, 0, 0.2], "edge1": [0.4, 0, 0], "edge2": [0, 0, -0.4], "material": "chrome"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "grid", "type": "illuminance_grid", "corner": [-3, 1, -3], "edge1": [6, 0, 0], "edge2": [0, 0, 6],
                "counts": [12, 12], "normal": [0, -1, 0]},
               {"name": "grid-up", "type": "illuminance_grid", "corner": [-3, 1, -3], "edge1": [6, 0, 0],
                "edge2": [0, 0, 6], "counts": [12, 12], "normal": [0, 1, 0]}]
  })", {.radius = 0.05f});
  const std::vector<std::size_t> centre{5 * 12 + 5, 5 * 12 + 6, 6 * 12 + 5, 6 * 12 + 6};
  EXPECT_EQ(c.report.probe_points_reached[0], centre);
  ASSERT_EQ(c.report.probe_warnings[0].size(), 1u);
  EXPECT_NE(c.report.probe_warnings[0][0].find("4 of 144 points"), std::string::npos) << c.report.probe_warnings[0][0];
  EXPECT_TRUE(c.report.probe_warnings[1].empty());
  EXPECT_TRUE(c.report.probe_points_reached[1].empty());
}

}  // namespace
}  // namespace candela
