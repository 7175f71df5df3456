// The spot and directional lights of the JSON scene format.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "photometry/photometry.h"
#include "scenes/scene.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"
#include "spectral/spectral_integration.h"
#include "spectral/wavelength_range.h"

namespace candela {
namespace {

SceneDescription lights(const std::string& light_json) {
  return parse_scene(R"({"lights": [)" + light_json + "]}", "s.json");
}

std::string error_of(const std::string& light_json) {
  try {
    lights(light_json);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(SceneLights, SpotIntensityOrBeamFlux) {
  const auto a = lights(R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -2, 0], "cone_angle": 30,
                            "falloff_start": 20, "intensity": 500, "spectrum": "A"})");
  ASSERT_EQ(a.lights.size(), 1u);
  const auto& s = a.lights[0];
  EXPECT_EQ(s.kind, LightDescription::Kind::spot);
  EXPECT_FLOAT_EQ(s.cone_angle_deg, 30.0f);
  EXPECT_FLOAT_EQ(s.falloff_start_deg, 20.0f);
  EXPECT_NEAR(luminous_intensity(s.spectrum).value, 500.0, 1e-9);
  // Flux of a hard-edged beam: I = flux / (2 pi (1 - cos 30 deg)).
  const auto b = lights(R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_angle": 30, "flux": 1000})");
  EXPECT_FLOAT_EQ(b.lights[0].falloff_start_deg, 30.0f);  // default: no falloff
  EXPECT_NEAR(luminous_intensity(b.lights[0].spectrum).value, 1000.0 / (2.0 * std::numbers::pi * (1.0 - std::cos(30 * kDeg))),
              1e-9);
  // With falloff the beam holds 2 pi [(1 - cos 20) + (cos 20 - cos 30) / 3] sr per cd.
  const auto c = lights(R"({"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_angle": 30,
                            "falloff_start": 20, "flux": 1000})");
  const double beam = 2.0 * std::numbers::pi * ((1.0 - std::cos(20 * kDeg)) + (std::cos(20 * kDeg) - std::cos(30 * kDeg)) / 3.0);
  EXPECT_NEAR(luminous_intensity(c.lights[0].spectrum).value, 1000.0 / beam, 1e-9);
  // Built into the scene: its luminous flux is the one asked for.
  const auto scene = Scene::build(c);
  ASSERT_EQ(scene->lights().size(), 1u);
  EXPECT_NEAR(scene->lights()[0]->luminous_flux().value, 1000.0, 1e-6);
}

TEST(SceneLights, DirectionalIlluminanceOrIrradiance) {
  const auto a = lights(R"({"type": "directional", "direction": [1, -1, 0], "illuminance": 100000, "angular_diameter": 0.53})");
  EXPECT_EQ(a.lights[0].kind, LightDescription::Kind::directional);
  EXPECT_NEAR(illuminance(a.lights[0].spectrum).value, 100000.0, 1e-6);
  EXPECT_FLOAT_EQ(a.lights[0].angular_diameter_deg, 0.53f);
  const auto b = lights(R"({"type": "directional", "direction": [0, -1, 0], "irradiance": 800, "spectrum": "D65"})");
  EXPECT_NEAR(integrate(b.lights[0].spectrum, kLambdaMin, kLambdaMax), 800.0, 1e-9);
  EXPECT_FLOAT_EQ(b.lights[0].angular_diameter_deg, 0.0f);
  const auto scene = Scene::build(a);
  EXPECT_TRUE(scene->lights()[0]->is_delta() == false);
  EXPECT_TRUE(Scene::build(b)->lights()[0]->is_delta());
}

// Lights at infinity may be combined: each is in lights() and, in scene order, in infinite_lights().
TEST(SceneLights, SeveralLightsAtInfinity) {
  const auto scene = Scene::build(lights(R"({"type": "overcast_sky", "zenith_luminance": 3000},
                                            {"type": "point", "position": [0, 2, 0], "intensity": 100},
                                            {"type": "environment", "luminance": 10},
                                            {"type": "overcast_sky", "horizontal_illuminance": 500, "up": [0, 0, 1]})"));
  ASSERT_EQ(scene->lights().size(), 4u);
  ASSERT_EQ(scene->infinite_lights().size(), 3u);
  EXPECT_EQ(scene->infinite_lights()[0], scene->lights()[0]);
  EXPECT_EQ(scene->infinite_lights()[1], scene->lights()[2]);
  EXPECT_EQ(scene->infinite_lights()[2], scene->lights()[3]);
}

TEST(SceneLights, ErrorsNameTheKey) {
  EXPECT_NE(error_of(R"({"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "cone_angle": 30,
                         "falloff_start": 40, "intensity": 1})")
                .find("lights[0].falloff_start"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "spot", "position": [0, 0, 0], "direction": [0, 0, 0], "cone_angle": 30, "intensity": 1})")
                .find("lights[0].direction: expected a non-zero vector"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "spot", "position": [0, 0, 0], "direction": [0, 1, 0], "cone_angle": 0, "intensity": 1})")
                .find("lights[0].cone_angle"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "directional", "direction": [0, -1, 0], "illuminance": 1, "irradiance": 1})")
                .find("only one of illuminance, irradiance"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "directional", "direction": [0, -1, 0], "illuminance": 1, "angular_diameter": 180})")
                .find("lights[0].angular_diameter"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "directional", "direction": [0, -1, 0], "intensity": 1})").find("one of the keys illuminance, irradiance"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type": "laser", "intensity": 1})").find("point, spot, directional, environment"), std::string::npos);
}

}  // namespace
}  // namespace candela
