#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "integrators/renderer.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

struct Rendered {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Film> film;
};

Rendered render(const std::string& json, int spp, int size, int threads = 0, std::uint64_t seed = 1,
                LightSelection selection = LightSelection::power) {
  const SceneDescription d = parse_scene(json, "test.json");
  Rendered r{Scene::build(d, selection), nullptr};
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, size, size);
  r.film = std::make_unique<Film>(size, size);
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = 8;
  s.seed = seed;
  s.threads = threads;
  render_image(*r.scene, camera, s, *r.film, {});
  return r;
}

double y_of(const Film& f, int x, int y) {
  double xyz[3];
  f.xyz(x, y, xyz);
  return xyz[1];
}

// An emitter given by flux Phi (lm) has luminance Phi / (pi A), A the whole
// shape's area; a mesh of several triangles shares the flux.
TEST(EmissionByFlux, RectangleAndMeshShareTheirFlux) {
  const double flux = 1000.0;
  const std::string rect = R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 5},
    "shapes": [{"type": "rectangle", "corner": [-1, -0.5, 0], "edge1": [2, 0, 0], "edge2": [0, 1, 0],
                "emission": {"spectrum": "D65", "flux": 1000}}]
  })";
  const auto r = render(rect, 16, 3);
  const double exact = flux / (std::numbers::pi * 2.0);
  EXPECT_LT(std::abs(y_of(*r.film, 1, 1) - exact), 4 * r.film->y_standard_error(1, 1) + 1e-9 * exact)
      << y_of(*r.film, 1, 1) << " vs " << exact;
  // The same 2 m2 as a mesh of four triangles (two squares of 1 m2 each), given the same flux in all.
  const std::string mesh = R"({
    "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 5},
    "shapes": [{"type": "mesh", "positions": [-1,-0.5,0, 0,-0.5,0, 0,0.5,0, -1,0.5,0, 1,-0.5,0, 1,0.5,0],
                "indices": [0,1,2, 0,2,3, 1,4,5, 1,5,2],
                "emission": {"spectrum": "D65", "flux": 1000}}]
  })";
  const auto m = render(mesh, 16, 3);
  EXPECT_LT(std::abs(y_of(*m.film, 1, 1) - exact), 4 * m.film->y_standard_error(1, 1) + 1e-9 * exact)
      << y_of(*m.film, 1, 1) << " vs " << exact;
  // Two-sided: the flux leaves both sides, so each side has half the luminance.
  const std::string two = R"({
    "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 5},
    "shapes": [{"type": "rectangle", "corner": [-1, -0.5, 0], "edge1": [2, 0, 0], "edge2": [0, 1, 0],
                "emission": {"spectrum": "D65", "flux": 1000, "two_sided": true}}]
  })";
  const auto t = render(two, 16, 3);
  EXPECT_LT(std::abs(y_of(*t.film, 1, 1) - exact / 2), 4 * t.film->y_standard_error(1, 1) + 1e-9 * exact);
  // One-sided, seen from behind: black.
  const std::string behind = R"({
    "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 5},
    "shapes": [{"type": "rectangle", "corner": [-1, -0.5, 0], "edge1": [2, 0, 0], "edge2": [0, 1, 0],
                "emission": {"spectrum": "D65", "flux": 1000}}]
  })";
  EXPECT_EQ(y_of(*render(behind, 4, 3).film, 1, 1), 0.0);
}

// The image is a function of the seed alone: 1 thread and 2 threads give the same bits.
TEST(Renderer, DeterministicWhateverTheThreadCount) {
  const std::string scene = R"({
    "camera": {"position": [0, 1, 3], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov": 50},
    "materials": {"w": {"type": "lambert", "reflectance": 0.6}, "m": {"type": "mirror"}},
    "shapes": [{"type": "rectangle", "corner": [-2, 0, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "w"},
               {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "m"},
               {"type": "disk", "center": [0, 2, 0], "normal": [0, -1, 0], "radius": 0.3,
                "emission": {"spectrum": {"blackbody": 4000}, "luminance": 5000}}],
    "lights": [{"type": "point", "position": [1, 1.5, 1], "intensity": 50}]
  })";
  const auto a = render(scene, 8, 24, 1, 7);
  const auto b = render(scene, 8, 24, 2, 7);
  const auto c = render(scene, 8, 24, 2, 8);
  bool any_difference_with_other_seed = false;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      ASSERT_EQ(y_of(*a.film, x, y), y_of(*b.film, x, y)) << x << "," << y;
      any_difference_with_other_seed |= y_of(*a.film, x, y) != y_of(*c.film, x, y);
    }
  EXPECT_TRUE(any_difference_with_other_seed);
}

// A render stopped at once (Ctrl-C before the first tile) still finishes its
// first pass: every pixel has exactly one sample, the stop is reported, and
// the pixels equal those of an uninterrupted 1-spp render.
TEST(Renderer, StoppedRenderStillCoversEveryPixel) {
  const std::string scene = R"({
    "camera": {"position": [0, 1, 3], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov": 50},
    "materials": {"w": {"type": "lambert", "reflectance": 0.6}},
    "shapes": [{"type": "rectangle", "corner": [-2, 0, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "w"}],
    "lights": [{"type": "point", "position": [0, 1.5, 0], "intensity": 50}]
  })";
  const SceneDescription d = parse_scene(scene, "stop.json");
  const auto built = Scene::build(d);
  const Camera camera(d.camera->position, d.camera->look_at, d.camera->up, d.camera->fov_deg, 40, 40);
  RenderSettingsResolved s;
  s.spp = 64;
  s.seed = 3;
  const std::atomic<bool> cancelled{true};
  RenderControl control;
  control.cancel = &cancelled;
  Film stopped(40, 40);
  const RenderStats stats = render_image(*built, camera, s, stopped, control);
  EXPECT_TRUE(stats.stopped_early);
  EXPECT_EQ(stats.passes_completed, 1);
  EXPECT_EQ(stats.paths, 40u * 40u);
  s.spp = 1;
  Film one(40, 40);
  render_image(*built, camera, s, one, {});
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      ASSERT_EQ(stopped.samples(x, y), 1u) << x << "," << y;
      ASSERT_EQ(y_of(stopped, x, y), y_of(one, x, y)) << x << "," << y;
    }
}

// Power-proportional and uniform light selection estimate the same image.
TEST(Renderer, LightSelectionStrategiesAgree) {
  const std::string scene = R"({
    "camera": {"position": [0, 3, 0.01], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40},
    "materials": {"w": {"type": "lambert", "reflectance": 0.7}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "w"},
               {"type": "disk", "center": [1, 2, 0], "normal": [0, -1, 0], "radius": 0.2,
                "emission": {"spectrum": "D65", "luminance": 20000}}],
    "lights": [{"type": "point", "position": [-1, 1, 0], "intensity": 20},
               {"type": "point", "position": [0, 1.5, 1], "spectrum": "A", "intensity": 300}]
  })";
  const auto p = render(scene, 128, 4, 0, 1, LightSelection::power);
  const auto u = render(scene, 128, 4, 0, 2, LightSelection::uniform);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const double sp = p.film->y_standard_error(x, y), su = u.film->y_standard_error(x, y);
      EXPECT_LT(std::abs(y_of(*p.film, x, y) - y_of(*u.film, x, y)), 4 * std::sqrt(sp * sp + su * su))
          << x << "," << y << ": " << y_of(*p.film, x, y) << " vs " << y_of(*u.film, x, y);
    }
}

}  // namespace
}  // namespace candela
