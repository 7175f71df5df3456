// Renders of the scene additions of issue 3: a glTF model against the same
// scene written in JSON, spot lights and directional lights against their
// closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "imaging/scratch_directory.h"
#include "integrators/renderer.h"
#include "scenes/scene_loader.h"
#include "scenes/test_model.h"
#include "spectral/rgb_color_space.h"

namespace candela {
namespace {

struct Rendered {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Film> film;
  double y(int x, int row) const {
    double xyz[3];
    film->xyz(x, row, xyz);
    return xyz[1];
  }
  double sigma(int x, int row) const { return film->y_standard_error(x, row); }
};

Rendered render(const SceneDescription& d, int spp, int max_depth, std::uint64_t seed) {
  Rendered r{Scene::build(d), nullptr};
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, c.width, c.height);
  r.film = std::make_unique<Film>(c.width, c.height);
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = max_depth;
  s.seed = seed;
  render_image(*r.scene, camera, s, *r.film, {});
  return r;
}

// The glTF model (node hierarchy, materials, emission, KHR point light)
// renders like the JSON scene with rectangles, materials and a point light
// given directly: every pixel within 4 combined standard errors, at
// different seeds.
TEST(GltfRender, ModelMatchesTheSameSceneInJson) {
  test::ScratchDirectory dir;
  test::GltfBuilder::write(dir / "model.gltf", test::reference_model().gltf_text());
  test::GltfBuilder::write(dir / "scene.json", std::string("{") + test::reference_camera_json() +
                                                   R"(, "shapes": [{"type": "gltf", "file": "model.gltf"}]})");
  const SceneDescription from_gltf = load_scene_file((dir / "scene.json").string());
  const double lamp = 20.0 * linear_srgb().to_xyz({1.0, 0.9, 0.7}).y;
  const SceneDescription from_json = parse_scene(test::reference_scene_json(lamp), "reference.json");
  const auto a = render(from_gltf, 1024, 3, 1);
  const auto b = render(from_json, 1024, 3, 2);
  double worst = 0.0, lit = 0.0, lamp_pixels = 0.0;
  for (int row = 0; row < 8; ++row)
    for (int x = 0; x < 8; ++x) {
      const double combined = std::hypot(a.sigma(x, row), b.sigma(x, row));
      const double diff = std::abs(a.y(x, row) - b.y(x, row));
      EXPECT_LE(diff, 4.0 * combined + 1e-9) << x << "," << row << ": " << a.y(x, row) << " vs " << b.y(x, row)
                                             << " +- " << combined;
      if (combined > 0.0) worst = std::max(worst, diff / combined);
      lit += a.y(x, row) > 0.5 ? 1 : 0;
      lamp_pixels += a.y(x, row) > 8.0 ? 1 : 0;
    }
  // Not vacuous: the floor is lit and the lamp is seen.
  EXPECT_GE(lit, 30);
  EXPECT_GE(lamp_pixels, 1);
  std::cout << "[ figures  ] glTF vs JSON: worst pixel difference " << worst << " combined sigma; centre "
            << a.y(4, 4) << " vs " << b.y(4, 4) << " cd/m2\n";
}

// A spot light of I cd pointing down from height h over a Lambertian plane
// of reflectance rho: luminance rho I / (pi h^2) under it and 0 outside the cone.
TEST(GltfRender, SpotLightOverLambertianPlane) {
  const double rho = 0.5, intensity = 400.0, h = 2.0;
  const SceneDescription d = parse_scene(R"({
    "camera": {"position": [0, 1, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 90, "resolution": [9, 9]},
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-50, 0, 50], "edge1": [100, 0, 0], "edge2": [0, 0, -100], "material": "grey"}],
    "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_angle": 20, "falloff_start": 10,
                "spectrum": "A", "intensity": 400}]
  })", "spot.json");
  const auto r = render(d, 1024, 1, 1);
  // The centre pixel averages rho I cos^3(theta) / (pi h^2) over its footprint on
  // the plane, the square of half-width 1/9 m (camera 1 m above, fov 90, 9 pixels).
  const double a = 1.0 / 9.0;
  const int n = 200;
  double mean_cos3 = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = -a + (i + 0.5) * 2 * a / n, z = -a + (j + 0.5) * 2 * a / n;
      mean_cos3 += std::pow(h / std::sqrt(h * h + x * x + z * z), 3.0) / (n * n);
    }
  const double exact = rho * intensity / (std::numbers::pi * h * h) * mean_cos3;
  EXPECT_LT(std::abs(r.y(4, 4) - exact), 4 * r.sigma(4, 4) + 1e-5 * exact) << r.y(4, 4) << " vs " << exact;
  // The corner pixels see the plane about 45 deg off the axis from the light: outside the 20 deg cone.
  EXPECT_EQ(r.y(0, 0), 0.0);
  EXPECT_EQ(r.y(8, 8), 0.0);
  std::cout << "[ figures  ] spot: " << r.y(4, 4) << " +- " << r.sigma(4, 4) << " vs " << exact << " cd/m2\n";
}

// A sun of E lux at 60 deg from the normal of a Lambertian plane: luminance
// rho E cos(60 deg) / pi, for a delta sun and for a 20 deg disk (whose cap
// stays above the horizon, so the result is the same).
TEST(GltfRender, DirectionalLightOverLambertianPlane) {
  const double rho = 0.5, e = 10000.0;
  const double exact = rho * e * 0.5 / std::numbers::pi;
  for (const char* diameter : {"0", "0.53", "20"}) {
    const SceneDescription d = parse_scene(std::string(R"({
      "camera": {"position": [0, 1, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 30, "resolution": [3, 3]},
      "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
      "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "grey"}],
      "lights": [{"type": "directional", "direction": [-0.8660254037844386, -0.5, 0], "spectrum": "D65",
                  "illuminance": 10000, "angular_diameter": )") + diameter + "}]}",
                                           "sun.json");
    const auto r = render(d, 1024, 1, 1);
    for (int row = 0; row < 3; ++row)
      for (int x = 0; x < 3; ++x)
        EXPECT_LT(std::abs(r.y(x, row) - exact), 4 * r.sigma(x, row) + 1e-6 * exact)
            << diameter << " deg, pixel " << x << "," << row << ": " << r.y(x, row) << " vs " << exact;
    std::cout << "[ figures  ] sun " << diameter << " deg: " << r.y(1, 1) << " +- " << r.sigma(1, 1) << " vs " << exact
              << " cd/m2\n";
  }
}

}  // namespace
}  // namespace candela
