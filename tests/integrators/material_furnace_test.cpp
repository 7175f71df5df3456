#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "integrators/renderer.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// The rendered white furnace: a sphere of the material inside a uniform
// environment of luminance L = 100 cd/m2 renders at most L at every pixel
// (energy conservation), and exactly L for a mirror of reflectance 1 and a
// lossless dielectric (in expectation: within 4 standard errors).
struct FurnaceResult {
  double max_excess_sigma = -1e9;  // max over pixels of (Y - L) / sigma
  double max_abs_sigma = 0.0;      // max over pixels of |Y - L| / sigma
  double min_y = 1e30;
};

FurnaceResult furnace(const std::string& material_json, int spp) {
  const std::string scene = R"({
    "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 25},
    "render": {"max_depth": 64},
    "materials": {"m": )" + material_json + R"(},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })";
  const SceneDescription d = parse_scene(scene, "furnace.json");
  const auto s = Scene::build(d);
  const int n = 6;
  const Camera camera(d.camera->position, d.camera->look_at, d.camera->up, d.camera->fov_deg, n, n);
  Film film(n, n);
  RenderSettingsResolved settings;
  settings.spp = spp;
  settings.tracer.max_depth = 64;
  settings.seed = 5;
  render_image(*s, camera, settings, film, {});
  FurnaceResult r;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      double xyz[3];
      film.xyz(x, y, xyz);
      const double sigma = std::max(film.y_standard_error(x, y), 1e-6 * 100.0);
      r.max_excess_sigma = std::max(r.max_excess_sigma, (xyz[1] - 100.0) / sigma);
      r.max_abs_sigma = std::max(r.max_abs_sigma, std::abs(xyz[1] - 100.0) / sigma);
      r.min_y = std::min(r.min_y, xyz[1]);
    }
  return r;
}

TEST(MaterialFurnace, ConservingMaterialsRenderAtMostL) {
  for (const char* m : {
           R"({"type": "lambert", "reflectance": 0.8})",
           R"({"type": "modified_phong", "kd": 0.4, "ks": 0.6, "exponent": 20})",
           R"({"type": "modified_blinn_phong", "kd": 0.3, "ks": 0.7, "exponent": 50})",
           R"({"type": "ward", "kd": 0.2, "ks": 0.8, "alpha": [0.1, 0.3]})",
           R"({"type": "lafortune", "kd": 0.3, "lobes": [{"C": [-0.5, -0.5, 0.5], "n": 10}]})",
           R"({"type": "cook_torrance", "roughness": 0.5, "distribution": "ggx", "kd": 0.5, "ior": 1.5})",
           R"({"type": "cook_torrance", "roughness": 0.3, "distribution": "beckmann", "metal": "Au"})",
           R"({"type": "conductor", "metal": "Cu", "roughness": 0.2})",
           R"({"type": "conductor", "metal": "Ag"})"}) {
    const auto r = furnace(m, 64);
    EXPECT_LT(r.max_excess_sigma, 4.0) << m;
    std::printf("%s: min Y %.3f, max excess %.2f sigma\n", m, r.min_y, r.max_excess_sigma);
  }
}

TEST(MaterialFurnace, LosslessMaterialsRenderExactlyL) {
  for (const char* m : {R"({"type": "mirror", "reflectance": 1})", R"({"type": "dielectric", "ior": 1.5})",
                        R"({"type": "dielectric", "ior": "BK7"})"}) {
    const auto r = furnace(m, 128);
    EXPECT_LT(r.max_abs_sigma, 4.0) << m;
  }
}

}  // namespace
}  // namespace candela
