// Spatial light selection (lights/light_sampler.h) in renders: a floor under a grid of lights, seen straight down
// through an orthographic camera with direct light only, against the exact luminance of every pixel. Both
// selections are unbiased (every pixel within 4.5 standard errors, the image mean within 4), and the spatial one
// has less error: point lights (next-event estimation alone) and small area lights (next-event estimation and
// emitter hits, MIS-weighted with the spatial probabilities of the previous vertex).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "integrators/film.h"
#include "integrators/renderer.h"
#include "integrators/scene_camera.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

constexpr int kSize = 32;       // pixels a side, over 8 m: 0.25 m a pixel
constexpr double kRho = 0.5;    // the floor's reflectance
constexpr double kHeight = 1.0; // of the lights above the floor

// The 16 light positions: a 4 x 4 grid, 2 m apart.
std::vector<glm::dvec2> grid() {
  std::vector<glm::dvec2> g;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) g.push_back({-3.0 + 2.0 * i, -3.0 + 2.0 * j});
  return g;
}

std::string scene_with(const std::string& lights, const std::string& emitters) {
  return R"({
    "camera": {"projection": "orthographic", "view_height": 8, "position": [0, 0.5, 0], "look_at": [0, 0, 0],
               "up": [0, 0, -1], "resolution": [32, 32]},
    "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-6, 0, -6], "edge1": [0, 0, 12], "edge2": [12, 0, 0], "material": "floor"})" +
         emitters + R"(],
    "lights": [)" + lights + R"(]
  })";
}

// The floor point of a pixel's sub-position (orthographic: x along film x, z along film y).
glm::dvec3 floor_point(int px, int py, double sx, double sy) {
  return {-4.0 + 0.25 * (px + sx), 0.0, -4.0 + 0.25 * (py + sy)};
}

// The pixel's mean of rho / pi E over its square, E from irradiance(p), by a 16 x 16 midpoint rule.
template <class Irradiance>
double pixel_luminance(int px, int py, Irradiance&& irradiance) {
  constexpr int kSub = 16;
  double sum = 0.0;
  for (int i = 0; i < kSub; ++i)
    for (int j = 0; j < kSub; ++j) sum += irradiance(floor_point(px, py, (i + 0.5) / kSub, (j + 0.5) / kSub));
  return kRho / std::numbers::pi * sum / (kSub * kSub);
}

struct Outcome {
  double rel_mse = 0.0;     // mean over pixels of ((Y - exact) / exact)^2
  double worst_sigma = 0.0; // largest |Y - exact| / stderr
  double mean_sigma = 0.0;  // (image mean - exact mean) / its standard error
  double seconds = 0.0;
};

template <class Exact>
Outcome render(const std::string& json, LightSelection selection, int spp, Exact&& exact) {
  const SceneDescription d = parse_scene(json, "grid.json");
  const auto scene = Scene::build(d, selection);
  Film film(kSize, kSize);
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = 1;
  s.seed = 17;
  s.threads = 1;
  const auto t0 = std::chrono::steady_clock::now();
  render_image(*scene, scene_camera(*d.camera), s, film, {});
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double diff = 0.0, var = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      double xyz[3];
      film.xyz(x, y, xyz);
      const double e = exact(x, y), sigma = film.y_standard_error(x, y);
      EXPECT_GT(sigma, 0.0);
      const double dev = std::abs(xyz[1] - e) / sigma;
      o.worst_sigma = std::max(o.worst_sigma, dev);
      EXPECT_LT(dev, 4.5) << "pixel " << x << "," << y << ": " << xyz[1] << " against " << e;
      o.rel_mse += std::pow((xyz[1] - e) / e, 2) / (kSize * kSize);
      diff += xyz[1] - e, var += sigma * sigma;
    }
  o.mean_sigma = diff / std::sqrt(var);
  EXPECT_LT(std::abs(o.mean_sigma), 4.0);
  return o;
}

void report(const char* what, const Outcome& power, const Outcome& spatial) {
  std::printf("[ figures  ] %s: relMSE power %.3g (%.3f s), spatial %.3g (%.3f s): ratio %.3f; worst pixel %.2f and "
              "%.2f sigma, image mean %.2f and %.2f sigma\n",
              what, power.rel_mse, power.seconds, spatial.rel_mse, spatial.seconds, spatial.rel_mse / power.rel_mse,
              power.worst_sigma, spatial.worst_sigma, power.mean_sigma, spatial.mean_sigma);
}

// 16 point lights of 50 cd: E = sum I h / d^3.
TEST(LightSelectionRender, PointLightGridSpatialIsUnbiasedWithLessError) {
  std::string lights;
  for (const auto& g : grid())
    lights += std::string(lights.empty() ? "" : ", ") + R"({"type": "point", "position": [)" + std::to_string(g.x) +
              ", 1, " + std::to_string(g.y) + R"(], "spectrum": "D65", "intensity": 50})";
  const std::string json = scene_with(lights, "");
  std::vector<double> exact(kSize * kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      exact[y * kSize + x] = pixel_luminance(x, y, [](const glm::dvec3& p) {
        double e = 0.0;
        for (const auto& g : grid()) {
          const glm::dvec3 to(g.x - p.x, kHeight, g.y - p.z);
          const double d = glm::length(to);
          e += 50.0 * kHeight / (d * d * d);
        }
        return e;
      });
  const auto at = [&](int x, int y) { return exact[y * kSize + x]; };
  const Outcome power = render(json, LightSelection::power, 16, at);
  const Outcome spatial = render(json, LightSelection::spatial, 16, at);
  report("16 point lights", power, spatial);
  EXPECT_LT(spatial.rel_mse, 0.5 * power.rel_mse);
}

// The irradiance at p (normal +y) from a Lambertian polygon of radiance L above it: Lambert's contour formula,
// E = L / 2 sum over edges of the angle the edge subtends times the cosine of its plane's normal with +y.
double polygon_irradiance(const glm::dvec3& p, const std::vector<glm::dvec3>& corners, double radiance) {
  double sum = 0.0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const glm::dvec3 a = glm::normalize(corners[k] - p), b = glm::normalize(corners[(k + 1) % corners.size()] - p);
    const glm::dvec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len <= 0.0) continue;
    sum += std::atan2(len, glm::dot(a, b)) * (c.y / len);
  }
  return 0.5 * radiance * std::abs(sum);
}

// 16 squares of 0.4 m facing down, 1000 cd/m^2: the floor's direct light by next-event estimation and by BSDF rays
// that hit an emitter, MIS-weighted (the camera, 0.5 m above the floor, does not see the emitters).
TEST(LightSelectionRender, AreaLightGridSpatialIsUnbiasedWithLessError) {
  std::string emitters;
  for (const auto& g : grid())
    emitters += R"(, {"type": "rectangle", "corner": [)" + std::to_string(g.x - 0.2) + ", 1, " + std::to_string(g.y - 0.2) +
                R"(], "edge1": [0.4, 0, 0], "edge2": [0, 0, 0.4], "emission": {"spectrum": "D65", "luminance": 1000}})";
  const std::string json = scene_with("", emitters);
  std::vector<double> exact(kSize * kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      exact[y * kSize + x] = pixel_luminance(x, y, [](const glm::dvec3& p) {
        double e = 0.0;
        for (const auto& g : grid())
          e += polygon_irradiance(p,
                                  {{g.x - 0.2, kHeight, g.y - 0.2}, {g.x + 0.2, kHeight, g.y - 0.2},
                                   {g.x + 0.2, kHeight, g.y + 0.2}, {g.x - 0.2, kHeight, g.y + 0.2}},
                                  1000.0);
        return e;
      });
  const auto at = [&](int x, int y) { return exact[y * kSize + x]; };
  const Outcome power = render(json, LightSelection::power, 16, at);
  const Outcome spatial = render(json, LightSelection::spatial, 16, at);
  report("16 area lights", power, spatial);
  EXPECT_LT(spatial.rel_mse, 0.5 * power.rel_mse);
}

}  // namespace
}  // namespace candela
