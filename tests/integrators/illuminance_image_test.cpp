#include "integrators/illuminance_image.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <cmath>
#include <vector>
#include <glm/geometric.hpp>

#include "scenes/scene_loader.h"

namespace candela {
namespace {

// A 10 m x 10 m floor (y = 0) under a 1000 cd point light 2 m above its centre, seen obliquely.
constexpr const char* kLitFloor = R"({
  "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
  "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"}],
  "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
  "camera": {"position": [0, 3, 6], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 70}
})";

// The lit floor, built, and its camera at a test resolution.
struct LitFloor {
  std::unique_ptr<Scene> scene;
  Camera camera;
};
LitFloor lit_floor(int width, int height) {
  const SceneDescription d = parse_scene(kLitFloor, "lit-floor.json");
  const auto& c = *d.camera;
  return {Scene::build(d), Camera(c.position, c.look_at, c.up, c.fov_deg, width, height)};
}

TEST(integrators_IlluminanceImage, PointLightOnAPlaneGivesIntensityTimesCosineOverDistanceSquared) {
  const auto [scene, camera] = lit_floor(40, 30);
  IlluminanceImageSettings settings;
  settings.samples = 16;
  settings.seed = 7;
  const IlluminanceImage img = render_illuminance_image(*scene, camera, settings);
  ASSERT_EQ(img.width, 40);
  ASSERT_EQ(img.height, 30);
  const glm::vec3 light(0.0f, 2.0f, 0.0f);
  int checked = 0, missed = 0;
  double worst_sigma = 0.0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      // The point seen through the pixel's centre, on the plane y = 0.
      const CameraRay r = camera.generate_ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      const double t = r.direction.y < 0.0f ? -r.origin.y / r.direction.y : -1.0;
      const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
      if (t < 0.0 || std::abs(p.x) > 5.0 || std::abs(p.z) > 5.0) {
        EXPECT_TRUE(std::isnan(img.at(x, y))) << x << "," << y;  // no surface: no value, not 0
        ++missed;
        continue;
      }
      const glm::dvec3 to_light = glm::dvec3(light) - p;
      const double dist = glm::length(to_light), cos_theta = to_light.y / dist;
      const double exact = 1000.0 * cos_theta / (dist * dist);
      const double sigma = img.error_at(x, y);
      ASSERT_TRUE(std::isfinite(img.at(x, y))) << x << "," << y;
      // 4 sigma, plus float rounding of the point and the shadow ray (1e-4 relative).
      EXPECT_LT(std::abs(img.at(x, y) - exact), 4.0 * sigma + 1e-4 * exact) << x << "," << y << " exact " << exact;
      worst_sigma = std::max(worst_sigma, sigma / exact);
      EXPECT_EQ(img.non_finite[static_cast<std::size_t>(y) * 40 + x], 0u);
      ++checked;
    }
  EXPECT_GT(checked, 600);
  EXPECT_GT(missed, 20);  // the top rows see past the floor
  EXPECT_LT(worst_sigma, 0.05);
  // Deterministic for a seed, whatever the thread count.
  settings.threads = 1;
  const IlluminanceImage one = render_illuminance_image(*scene, camera, settings);
  for (std::size_t i = 0; i < img.lux.size(); ++i)
    if (!std::isnan(img.lux[i])) {
      ASSERT_EQ(one.lux[i], img.lux[i]);
    }
  settings.samples = 0;
  EXPECT_THROW(render_illuminance_image(*scene, camera, settings), std::invalid_argument);
}

// A run stopped after its second round (by the cancel flag, set from the progress callback) holds 2 samples in
// every pixel and is bit for bit the whole run of 2 samples; a whole run reports every round's progress and no stop.
TEST(integrators_IlluminanceImage, StoppedRunKeepsItsRoundsExactly) {
  const auto [scene, camera] = lit_floor(20, 15);
  IlluminanceImageSettings settings;
  settings.samples = 16;
  settings.seed = 5;
  std::atomic<bool> cancel{false};
  std::vector<double> fractions;
  RenderControl control;
  control.cancel = &cancel;
  control.progress = [&](double done, double) {
    fractions.push_back(done);
    if (done >= 2.0 / 16.0) cancel = true;
  };
  const IlluminanceImage stopped = render_illuminance_image(*scene, camera, settings, control);
  EXPECT_TRUE(stopped.stopped_early);
  EXPECT_EQ(stopped.samples_per_pixel, 2);
  EXPECT_EQ(fractions, (std::vector<double>{1.0 / 16.0, 2.0 / 16.0}));
  settings.samples = 2;
  const IlluminanceImage two = render_illuminance_image(*scene, camera, settings);
  EXPECT_FALSE(two.stopped_early);
  int lit = 0;
  for (std::size_t i = 0; i < two.lux.size(); ++i) {
    if (std::isnan(two.lux[i])) {
      EXPECT_TRUE(std::isnan(stopped.lux[i])) << i;
      continue;
    }
    ASSERT_EQ(stopped.lux[i], two.lux[i]) << i;
    ASSERT_EQ(stopped.standard_error[i], two.standard_error[i]) << i;
    ++lit;
  }
  EXPECT_GT(lit, 100);
  // A whole run: rounds of 1, 1, 2, 4, 8 and then 8 samples, never stopped.
  settings.samples = 24;
  fractions.clear();
  cancel = false;
  control.progress = [&](double done, double) { fractions.push_back(done); };
  const IlluminanceImage whole = render_illuminance_image(*scene, camera, settings, control);
  EXPECT_FALSE(whole.stopped_early);
  EXPECT_EQ(whole.samples_per_pixel, 24);
  EXPECT_EQ(fractions, (std::vector<double>{1.0 / 24, 2.0 / 24, 4.0 / 24, 8.0 / 24, 16.0 / 24, 1.0}));
}

// A spot light 2 m above the floor at (0, 0, -2), pointing down (uniform 1000 cd within 25 degrees, none beyond 30),
// and a vertical mirror at z = -3 from y = 0.8 up, which the spot does not reach (its lowest point is 39.8 degrees
// off the axis): no light reaches the floor by way of the mirror, and the floor seen in it is lit by the spot alone.
constexpr const char* kMirrorFloor = R"({
  "materials": {"floor": {"type": "lambert", "reflectance": 0.5}, "chrome": {"type": "mirror", "reflectance": 0.95}},
  "shapes": [
    {"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"},
    {"type": "rectangle", "corner": [-3, 0.8, -3], "edge1": [6, 0, 0], "edge2": [0, 2.2, 0], "material": "chrome"}],
  "lights": [{"type": "spot", "position": [0, 2, -2], "direction": [0, -1, 0], "cone_angle": 30, "falloff_start": 25,
              "spectrum": "D65", "intensity": 1000}],
  "camera": {"position": [0, 3, 0], "look_at": [0, 0.9, -3], "up": [0, 1, 0], "fov": 60}
})";

TEST(integrators_IlluminanceImage, SeenInAMirrorTheValueIsTheIlluminanceOfTheFloorPointBehindIt) {
  const SceneDescription d = parse_scene(kMirrorFloor, "mirror-floor.json");
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 60, 60);
  IlluminanceImageSettings settings;
  settings.samples = 16;
  settings.seed = 3;
  const IlluminanceImage img = render_illuminance_image(*scene, camera, settings);
  const glm::dvec3 spot(0.0, 2.0, -2.0);
  int via_mirror = 0, direct = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const CameraRay r = camera.generate_ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      glm::dvec3 o(r.origin), dir(r.direction);
      const double t_floor = dir.y < 0.0 ? -o.y / dir.y : INFINITY;
      const double t_mirror = dir.z < 0.0 ? (-3.0 - o.z) / dir.z : INFINITY;
      const glm::dvec3 m = o + t_mirror * dir;
      const bool mirrored = t_mirror < t_floor && std::abs(m.x) < 2.95 && m.y > 0.85 && m.y < 2.95;
      if (mirrored) o = m, dir.z = -dir.z;  // the mirror's reflection
      if (!(dir.y < 0.0)) continue;
      const glm::dvec3 p = o + (-o.y / dir.y) * dir;
      const glm::dvec3 to_spot = spot - p;
      const double dist = glm::length(to_spot), cos_theta = to_spot.y / dist;
      if (std::abs(p.x) > 5.0 || std::abs(p.z) > 5.0 || cos_theta < std::cos(24.0 * 3.14159265358979 / 180.0)) continue;
      const double exact = 1000.0 * cos_theta / (dist * dist);
      ASSERT_TRUE(std::isfinite(img.at(x, y))) << x << "," << y;
      EXPECT_LT(std::abs(img.at(x, y) - exact), 4.0 * img.error_at(x, y) + 1e-4 * exact)
          << x << "," << y << (mirrored ? " in the mirror" : "") << ", exact " << exact;
      ++(mirrored ? via_mirror : direct);
    }
  EXPECT_GT(via_mirror, 20);
  EXPECT_GT(direct, 20);
}

}  // namespace
}  // namespace candela
