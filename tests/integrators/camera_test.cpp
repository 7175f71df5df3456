// The camera's two projections: the geometry of their rays, project() as the inverse of generate_ray(), and an
// orthographic view of a plane under a point light against the inverse-square law, pixel by pixel (path tracer)
// and as an image mean (SPPM, whose first radius is a pixel's width in metres for parallel rays).
#include "integrators/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <numbers>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "integrators/film.h"
#include "integrators/renderer.h"
#include "integrators/scene_camera.h"
#include "integrators/sppm_integrator.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

TEST(Camera, OrthographicRaysAreParallelAndTileTheView) {
  // Looking down -y from (0, 1, 0), up -z: film x runs along +x and film y along +z.
  const Camera c = Camera::orthographic({0, 1, 0}, {0, 0, 0}, {0, 0, -1}, 2.0f, 24, 16);
  EXPECT_EQ(c.projection(), Projection::orthographic);
  EXPECT_FLOAT_EQ(c.pixel_size(), 0.125f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int k = 0; k < 1000; ++k) {
    const glm::vec2 film(24.0f * u(rng), 16.0f * u(rng));
    const CameraRay r = c.generate_ray(film);
    EXPECT_EQ(r.direction, glm::vec3(0, -1, 0));
    // The view is 3 m wide (aspect 24:16) and 2 m high, centred on the view axis, in the plane y = 1.
    EXPECT_NEAR(r.origin.x, -1.5f + 3.0f * film.x / 24.0f, 1e-6f);
    EXPECT_FLOAT_EQ(r.origin.y, 1.0f);
    EXPECT_NEAR(r.origin.z, -1.0f + 2.0f * film.y / 16.0f, 1e-6f);
  }
  EXPECT_THROW(Camera::orthographic({0, 1, 0}, {0, 0, 0}, {0, 0, -1}, 0.0f, 4, 4), std::invalid_argument);
  EXPECT_THROW(Camera::orthographic({0, 1, 0}, {0, 0, 0}, {0, 0, -1}, -1.0f, 4, 4), std::invalid_argument);
  EXPECT_THROW(Camera::orthographic({0, 1, 0}, {0, 0, 0}, {0, 0, -1}, NAN, 4, 4), std::invalid_argument);
  EXPECT_THROW(Camera::orthographic({0, 1, 0}, {0, 1, 0}, {0, 0, -1}, 1.0f, 4, 4), std::invalid_argument);
  EXPECT_THROW(Camera::orthographic({0, 1, 0}, {0, 0, 0}, {0, 1, 0}, 1.0f, 4, 4), std::invalid_argument);
}

// A point along a camera ray projects back to the film position the ray came from, for both projections and for
// tilted, off-origin poses; a point behind the camera does not project.
TEST(Camera, ProjectInvertsGenerateRay) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 position(10 * u(rng), 10 * u(rng), 10 * u(rng));
    const glm::vec3 look_at = position + glm::vec3(u(rng), u(rng), u(rng)) * 5.0f + glm::vec3(0, 0, 0.1f);
    const glm::vec3 up(u(rng), 1.0f, u(rng));
    const float w = static_cast<float>(8 + trial % 50), h = static_cast<float>(8 + (7 * trial) % 40);
    const int wi = static_cast<int>(w), hi = static_cast<int>(h);
    const Camera cameras[2] = {Camera(position, look_at, up, 10.0f + 150.0f * (u(rng) + 1.0f) / 2.0f, wi, hi),
                               Camera::orthographic(position, look_at, up, 0.1f + 5.0f * (u(rng) + 1.0f), wi, hi)};
    for (const Camera& c : cameras) {
      const glm::vec2 film(w * (u(rng) + 1.0f) / 2.0f, h * (u(rng) + 1.0f) / 2.0f);
      const CameraRay r = c.generate_ray(film);
      const float t = 0.5f + 10.0f * (u(rng) + 1.0f);
      glm::vec2 back;
      ASSERT_TRUE(c.project(r.origin + t * r.direction, back)) << trial;
      const double e = glm::length(back - film);
      worst = std::max(worst, e);
      EXPECT_LT(e, 2e-3) << trial << (c.projection() == Projection::orthographic ? " orthographic" : " perspective");
      EXPECT_FALSE(c.project(c.position() - t * glm::normalize(look_at - position), back)) << trial;
    }
  }
  std::printf("[ figures  ] worst round trip %.2g pixels\n", worst);
}

// Clipping planes: a camera ray's tmin and tmax reach the planes near and far metres along the view direction, for
// both projections; points before near or beyond far do not project; bad planes throw.
TEST(Camera, ClippingPlanesBoundEveryCameraRay) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const glm::vec3 position(1, 2, 3), look_at(0, 0, 0), up(0, 1, 0);
  const glm::vec3 forward = glm::normalize(look_at - position);
  const Camera cameras[2] = {Camera(position, look_at, up, 90.0f, 32, 24).clipped(0.5f, 4.0f),
                             Camera::orthographic(position, look_at, up, 2.0f, 32, 24).clipped(0.5f, 4.0f)};
  for (const Camera& c : cameras)
    for (int k = 0; k < 500; ++k) {
      const CameraRay r = c.generate_ray({32.0f * u(rng), 24.0f * u(rng)});
      EXPECT_NEAR(glm::dot(r.origin + r.tmin * r.direction - position, forward), 0.5f, 1e-5f);
      EXPECT_NEAR(glm::dot(r.origin + r.tmax * r.direction - position, forward), 4.0f, 1e-5f);
      const Ray ray = r.ray();
      EXPECT_EQ(ray.tmin, r.tmin);
      EXPECT_EQ(ray.tmax, r.tmax);
      glm::vec2 film;
      const float t = r.tmin + (r.tmax - r.tmin) * u(rng);
      EXPECT_TRUE(c.project(r.origin + t * r.direction, film));
      EXPECT_FALSE(c.project(r.origin + 0.9f * r.tmin * r.direction, film));
      EXPECT_FALSE(c.project(r.origin + 1.1f * r.tmax * r.direction, film));
    }
  const CameraRay plain = Camera(position, look_at, up, 90.0f, 32, 24).generate_ray({3, 4});
  EXPECT_EQ(plain.tmin, 0.0f);
  EXPECT_EQ(plain.tmax, std::numeric_limits<float>::infinity());
  const Camera c(position, look_at, up, 90.0f, 32, 24);
  EXPECT_THROW(c.clipped(-1.0f, 2.0f), std::invalid_argument);
  EXPECT_THROW(c.clipped(2.0f, 2.0f), std::invalid_argument);
  EXPECT_THROW(c.clipped(NAN, 2.0f), std::invalid_argument);
  EXPECT_THROW(c.clipped(INFINITY, INFINITY), std::invalid_argument);
  EXPECT_NO_THROW(c.clipped(0.0f, INFINITY));
}

double floor_pixel_luminance(int px, int py);  // below: the lit floor's exact pixel luminance

// A section view: the lit floor below, an opaque ceiling (facing down, unlit from above) between it and an
// orthographic camera above. Without clipping the camera sees the ceiling's dark back; with the near plane past the
// ceiling it sees the floor, lit exactly as without the ceiling (which is above the light, so it casts no shadow on
// the floor; direct light only).
TEST(Camera, NearClippingPlaneCutsAwayWhatHidesTheFloor) {
  const std::string scene = R"({
    "camera": {"projection": "orthographic", "view_height": 2, "position": [0, 3, 0], "look_at": [0, 0, 0],
               "up": [0, 0, -1], "resolution": [24, 16]CLIP},
    "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [
      {"type": "rectangle", "corner": [-5, 0, -5], "edge1": [0, 0, 10], "edge2": [10, 0, 0], "material": "floor"},
      {"type": "rectangle", "corner": [-5, 2.5, -5], "edge1": [10, 0, 0], "edge2": [0, 0, 10], "material": "floor"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 100}]
  })";
  const auto render = [&](const std::string& clip) {
    std::string text = scene;
    text.replace(text.find("CLIP"), 4, clip);
    const SceneDescription d = parse_scene(text, "section.json");
    const auto built = Scene::build(d);
    Film film(24, 16);
    RenderSettingsResolved s;
    s.spp = 64;
    s.tracer.max_depth = 1;
    s.seed = 7;
    render_image(*built, scene_camera(*d.camera), s, film, {});
    return film;
  };
  const Film closed = render(""), cut = render(R"(, "near": 0.6)");
  double worst = 0.0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      double a[3], b[3];
      closed.xyz(x, y, a);
      cut.xyz(x, y, b);
      EXPECT_EQ(a[1], 0.0) << x << "," << y;  // the ceiling's unlit top
      const double exact = floor_pixel_luminance(x, y);
      worst = std::max(worst, std::abs(b[1] / exact - 1.0));
      EXPECT_LT(std::abs(b[1] - exact), 4.5 * cut.y_standard_error(x, y)) << x << "," << y;
    }
  std::printf("[ figures  ] section view: every pixel within %.2g of the floor's exact luminance\n", worst);
  EXPECT_LT(worst, 3e-3);
}

// A Lambertian floor (rho = 0.5, y = 0) under a point light of I = 100 cd at height h = 2 m, seen straight down
// through an orthographic view 3 m x 2 m at 24 x 16 pixels. The luminance at (x, z) is rho / pi E with
// E = I h / d^3 (d the distance to the light); each pixel is the mean of that over its 0.125 m square, which a
// 16 x 16 midpoint rule gives to 1e-4. A perspective view, or a wrong scale of the view, puts other parts of the
// floor in the pixels (E falls from 25 lx at the centre to 12.3 lx in the corners).
constexpr const char* kFloorScene = R"({
  "camera": {"projection": "orthographic", "view_height": 2, "position": [0, 1, 0], "look_at": [0, 0, 0],
             "up": [0, 0, -1], "resolution": [24, 16]},
  "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
  "shapes": [{"type": "rectangle", "corner": [-5, 0, -5], "edge1": [0, 0, 10], "edge2": [10, 0, 0], "material": "floor"}],
  "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 100}]
})";

double floor_pixel_luminance(int px, int py) {
  constexpr int kSub = 16;
  double sum = 0.0;
  for (int i = 0; i < kSub; ++i)
    for (int j = 0; j < kSub; ++j) {
      const double x = -1.5 + 0.125 * (px + (i + 0.5) / kSub), z = -1.0 + 0.125 * (py + (j + 0.5) / kSub);
      const double d2 = x * x + z * z + 4.0;
      sum += 0.5 / std::numbers::pi * 100.0 * 2.0 / (d2 * std::sqrt(d2));
    }
  return sum / (kSub * kSub);
}

TEST(Camera, OrthographicViewOfALitFloorFollowsTheInverseSquareLaw) {
  const SceneDescription d = parse_scene(kFloorScene, "floor.json");
  const auto scene = Scene::build(d);
  const Camera camera = scene_camera(*d.camera);
  Film film(24, 16);
  RenderSettingsResolved s;
  s.spp = 64;
  s.tracer.max_depth = 1;
  s.seed = 7;
  render_image(*scene, camera, s, film, {});
  double worst = 0.0, worst_rel = 0.0, sum = 0.0, exact_sum = 0.0, var_sum = 0.0, rel_sigma = 0.0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      double xyz[3];
      film.xyz(x, y, xyz);
      const double exact = floor_pixel_luminance(x, y), sigma = film.y_standard_error(x, y);
      ASSERT_GT(sigma, 0.0);
      const double dev = std::abs(xyz[1] - exact) / sigma;
      worst = std::max(worst, dev);
      EXPECT_LT(dev, 4.5) << "pixel " << x << "," << y << ": " << xyz[1] << " cd/m2 against " << exact;
      worst_rel = std::max(worst_rel, std::abs(xyz[1] / exact - 1.0));
      rel_sigma = std::max(rel_sigma, sigma / exact);
      sum += xyz[1], exact_sum += exact, var_sum += sigma * sigma;
    }
  const double mean_dev = (sum - exact_sum) / std::sqrt(var_sum);
  std::printf("[ figures  ] 384 pixels: worst %.2f sigma, %.2g relative (largest sigma %.2g relative); image mean "
              "%.5f against %.5f cd/m2 (%.2f sigma)\n",
              worst, worst_rel, rel_sigma, sum / 384, exact_sum / 384, mean_dev);
  EXPECT_LT(std::abs(mean_dev), 4.0);
  // stderr.Y treats the samples as independent, which makes it conservative with the default Owen-Sobol' sampler
  // (here 0.6 % against errors below 0.1 %). So that a small error of the view has to show, every pixel must also be
  // within 0.3 %: a view 1 % too high or wide moves the edge pixels by about 1 %.
  EXPECT_LT(worst_rel, 3e-3);
}

// SPPM's first radius is two pixel footprints: for parallel rays a pixel's width, not an angle times the distance
// (which is 0 here, and would leave the image black). Its image mean is within 2 % of the exact one (the kernel's
// bias on this smooth falloff is below 1 % at the first radius of 0.25 m and shrinks with the passes).
TEST(Camera, SppmRendersAnOrthographicView) {
  const SceneDescription d = parse_scene(kFloorScene, "floor.json");
  const auto scene = Scene::build(d);
  const Camera camera = scene_camera(*d.camera);
  SppmSettings settings;
  settings.max_depth = 1;
  settings.photons = 200000;
  const SppmIntegrator sppm(*scene, settings);
  Film film(24, 16);
  RenderSettingsResolved s;
  s.spp = 16;
  s.seed = 3;
  sppm.render(camera, s, film, {});
  double sum = 0.0, exact_sum = 0.0;
  int dark = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      double xyz[3];
      film.xyz(x, y, xyz);
      sum += xyz[1], exact_sum += floor_pixel_luminance(x, y);
      dark += !(xyz[1] > 0.0);
    }
  std::printf("[ figures  ] SPPM image mean %.5f against %.5f cd/m2 (%+.2f %%), %d dark pixels\n", sum / 384,
              exact_sum / 384, 100.0 * (sum / exact_sum - 1.0), dark);
  EXPECT_EQ(dark, 0);
  EXPECT_NEAR(sum / exact_sum, 1.0, 0.02);
}

}  // namespace
}  // namespace candela
