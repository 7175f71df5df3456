#include "integrators/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "scenes/scene_loader.h"

namespace candela {
namespace {

struct Rendered {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Film> film;
};

Rendered render(const std::string& json, int spp, int max_depth, int size) {
  const SceneDescription d = parse_scene(json, "test.json");
  Rendered r{Scene::build(d), nullptr};
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, size, size);
  r.film = std::make_unique<Film>(size, size);
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = max_depth;
  s.seed = 1;
  render_image(*r.scene, camera, s, *r.film, {});
  return r;
}

double y_of(const Film& f, int x, int y) {
  double xyz[3];
  f.xyz(x, y, xyz);
  return xyz[1];
}

// A Lambertian plane of reflectance rho under an isotropic point light of
// intensity I at height h: luminance rho I cos^3(theta) / (pi h^2) at the
// point seen at angle theta from the foot of the light. Each pixel is
// compared with that law averaged over the pixel's footprint (a 32 x 32
// quadrature of the box filter, so no bias budget is needed).
TEST(PathTracer, PointLightOverLambertianPlane) {
  const double rho = 0.5, intensity = 1000.0, h = 2.0;
  const std::string scene = R"({
    "camera": {"position": [0, 1, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 60},
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-50, 0, 50], "edge1": [100, 0, 0], "edge2": [0, 0, -100], "material": "grey"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "A", "intensity": 1000}]
  })";
  const int n = 9;
  const auto r = render(scene, 256, 1, n);
  const Camera camera({0, 1, 0}, {0, 0, 0}, {0, 0, -1}, 60.0f, n, n);
  const auto expected = [&](int px, int py) {
    double sum = 0.0;
    const int q = 32;
    for (int j = 0; j < q; ++j)
      for (int i = 0; i < q; ++i) {
        const float fq = static_cast<float>(q);
        const CameraRay ray = camera.generate_ray({static_cast<float>(px) + (static_cast<float>(i) + 0.5f) / fq,
                                                   static_cast<float>(py) + (static_cast<float>(j) + 0.5f) / fq});
        const double t = -ray.origin.y / ray.direction.y;  // the plane y = 0
        const double x = ray.origin.x + t * ray.direction.x, z = ray.origin.z + t * ray.direction.z;
        const double cos_theta = h / std::sqrt(x * x + z * z + h * h);
        sum += rho * intensity * cos_theta * cos_theta * cos_theta / (std::numbers::pi * h * h);
      }
    return sum / (q * q);
  };
  for (const auto& [px, py] : std::vector<std::pair<int, int>>{{4, 4}, {0, 4}, {8, 8}, {2, 6}, {0, 0}}) {
    const double exact = expected(px, py), sigma = r.film->y_standard_error(px, py);
    EXPECT_LT(std::abs(y_of(*r.film, px, py) - exact), 4 * sigma) << px << "," << py << ": " << y_of(*r.film, px, py)
                                                                   << " vs " << exact << " +- " << sigma;
  }
  // The centre pixel is close to the on-axis value rho I / (pi h^2).
  EXPECT_NEAR(expected(4, 4) / (rho * intensity / (std::numbers::pi * h * h)), 1.0, 2e-3);
}

// White furnace: a Lambertian sphere of reflectance rho inside a uniform
// environment of luminance L: every pixel, sphere or not, is L for rho = 1
// (in expectation), and the sphere converges to L for any rho as depth grows.
TEST(PathTracer, WhiteFurnace) {
  const std::string scene = R"({
    "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 30},
    "materials": {"white": {"type": "lambert", "reflectance": 1}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "white"}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })";
  const int n = 5;
  const auto r = render(scene, 512, 64, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double v = y_of(*r.film, x, y), sigma = r.film->y_standard_error(x, y);
      EXPECT_LT(std::abs(v - 100.0), 4 * sigma + 1e-3) << x << "," << y << ": " << v << " +- " << sigma;
    }
}

TEST(PathTracer, EmittingDiskSeenDirectly) {
  const std::string scene = R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 10},
    "shapes": [{"type": "disk", "center": [0, 0, 0], "normal": [0, 0, 1], "radius": 1,
                "emission": {"spectrum": {"blackbody": 3000}, "luminance": 10000}}]
  })";
  const auto r = render(scene, 64, 4, 3);
  // The centre pixel sees only the disk: its luminance, within 4 standard errors of the spectral estimate.
  EXPECT_LT(std::abs(y_of(*r.film, 1, 1) - 10000.0), 4 * r.film->y_standard_error(1, 1)) << y_of(*r.film, 1, 1);
}

}  // namespace
}  // namespace candela
