#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "integrators/probe_runner.h"
#include "integrators/probe_test_support.h"
#include "integrators/renderer.h"
#include "scenes/scene_loader.h"

// Numerical stability on stiff and extreme cases: scene scales from 1 mm to
// 100 km, twelve orders of magnitude of brightness in one scene, probes and
// cameras placed on or inside surfaces, coincident surfaces, and extreme
// material parameters. Every estimate is checked against its exact value
// within 4 standard errors (plus a stated bias bound where the geometry
// makes one), and every value must be finite.

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

template <typename... Args>
std::string fmt(const char* format, Args... args) {
  char buffer[4096];
  std::snprintf(buffer, sizeof buffer, format, static_cast<double>(args)...);
  return buffer;
}

ProbeRun measure(const std::string& json, std::uint64_t samples) {
  return test::run_scene_probes(json, samples, 11, "robustness.json");
}

// |estimate - exact| < 4 sigma + bias, the estimate finite, and sigma below max_rel_sigma of the value
// (so that the comparison has power); exact 0 needs an estimate of exactly 0.
void check(const ProbeRun& run, std::size_t probe, double exact, double bias, double max_rel_sigma,
           const std::string& what) {
  const auto& st = run.probes.at(probe).points.at(0).photopic;
  std::printf("%-40s exact %12.6g  estimate %12.6g  std_error %10.3g (%.2g rel)\n", what.c_str(), exact, st.mean(),
              st.standard_error(), exact != 0 ? st.standard_error() / exact : 0.0);
  ASSERT_TRUE(std::isfinite(st.mean())) << what;
  ASSERT_TRUE(std::isfinite(st.standard_error())) << what;
  if (exact == 0.0) {
    EXPECT_EQ(st.mean(), 0.0) << what;
    return;
  }
  EXPECT_LT(std::abs(st.mean() - exact), 4.0 * st.standard_error() + bias) << what << ": " << st.mean() << " vs " << exact;
  EXPECT_LT(st.standard_error(), max_rel_sigma * exact) << what;
}

struct Image {
  std::unique_ptr<Film> film;
  int size = 0;
  double y(int x, int row) const {
    double xyz[3];
    film->xyz(x, row, xyz);
    return xyz[1];
  }
  double sigma(int x, int row) const { return film->y_standard_error(x, row); }
  // Every tristimulus value of every pixel finite and non-negative.
  void expect_finite_and_non_negative(const std::string& what) const {
    int bad = 0;
    for (int row = 0; row < size; ++row)
      for (int x = 0; x < size; ++x) {
        double xyz[3];
        film->xyz(x, row, xyz);
        for (double v : xyz)
          if (!std::isfinite(v) || v < 0.0) ++bad;
      }
    EXPECT_EQ(bad, 0) << what << ": non-finite or negative tristimulus values";
  }
};

Image render(const std::string& json, int spp, int size, int max_depth) {
  const SceneDescription d = parse_scene(json, "robustness.json");
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, size, size);
  Image image{std::make_unique<Film>(size, size), size};
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = max_depth;
  s.seed = 13;
  s.threads = 0;
  render_image(*scene, camera, s, *image.film, {});
  return image;
}

void check_pixel(const Image& image, int x, int row, double exact, double bias, double max_rel_sigma,
                 const std::string& what) {
  const double y = image.y(x, row), sigma = image.sigma(x, row);
  std::printf("%-40s exact %12.6g  pixel    %12.6g  std_error %10.3g (%.2g rel)\n", what.c_str(), exact, y, sigma,
              sigma / exact);
  ASSERT_TRUE(std::isfinite(y)) << what;
  EXPECT_LT(std::abs(y - exact), 4.0 * sigma + bias) << what << ": " << y << " vs " << exact;
  EXPECT_LT(sigma, max_rel_sigma * exact) << what;
}

constexpr double kScales[] = {1e-3, 1.0, 1e3, 1e5};

// 1a. The integrating sphere at every scale: radius R, reflectance 0.5, an isotropic source of 1000 lm at the
//     centre. On the wall (a probe exactly on it) E = Phi / (4 pi R^2 (1 - rho)), a 1/R^2 law at fixed flux; the
//     same probe facing out of the sphere sees nothing. A ray that hit its own starting surface again would end the
//     path early (darker) or leak out of the sphere (lost energy): both show as a deficit against the exact value.
TEST(Robustness, IntegratingSphereAtEveryScale) {
  for (double r : kScales) {
    const std::string json = fmt(R"({
      "render": {"max_depth": 100000},
      "materials": {"wall": {"type": "lambert", "reflectance": 0.5}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": %.17g, "material": "wall"}],
      "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65", "flux": 1000}],
      "probes": [{"name": "wall", "type": "illuminance", "position": [0, %.17g, 0], "normal": [0, 1, 0]},
                 {"name": "outside", "type": "illuminance", "position": [0, %.17g, 0], "normal": [0, -1, 0]},
                 {"name": "tilted", "type": "illuminance", "position": [%.17g, %.17g, %.17g],
                  "normal": [-0.48, -0.6, -0.64]}]
    })", r, -r, -r, 0.48 * r, 0.6 * r, 0.64 * r);
    const auto run = measure(json, 4096);
    const double exact = 1000.0 / (4 * kPi * r * r * 0.5);
    check(run, 0, exact, 0.0, 1e-2, fmt("sphere R %g m, wall", r));
    check(run, 1, 0.0, 0.0, 0.0, fmt("sphere R %g m, facing out", r));
    // A wall point off the axes (its coordinates round differently), the probe along the inward normal.
    check(run, 2, exact, 0.0, 1e-2, fmt("sphere R %g m, oblique wall point", r));
  }
}

// 1b. A Lambertian floor (reflectance 0.6, 100 R wide) under a downward disk emitter of radius R / 2 at height 2 R
//     given by its flux Phi = 1000 R^2 lm (R in m): its luminance Phi / (pi^2 r^2) does not depend on R, and the
//     illuminance on the axis, E = pi L r^2 / (h^2 + r^2) = Phi / (pi (h^2 + r^2)) = 1000 / (4.25 pi) lx, does not
//     either; the floor's luminance rho E / pi is the same at every scale, measured by a probe on the floor, a
//     luminance probe 0.1 R above it and a rendered pixel. (The emitter has no material: it absorbs what the floor
//     sends back.) Bias: E falls off from the axis as 1 - 1.6 (x / R)^2; the luminance probe's 0.2-degree cone sees
//     x < 3.5e-4 R (2e-7 relative), the pixel (fov 1 deg from 0.2 R, 3 pixels) x < 2.5e-3 R (1e-5 relative).
TEST(Robustness, FloorUnderAFluxSpecifiedLightAtEveryScale) {
  const double e = 1000.0 / (4.25 * kPi), luminance = 0.6 * e / kPi;
  for (double r : kScales) {
    const std::string json = fmt(R"({
      "camera": {"position": [0, %.17g, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov": 1},
      "materials": {"grey": {"type": "lambert", "reflectance": 0.6}},
      "shapes": [{"type": "rectangle", "corner": [%.17g, 0, %.17g], "edge1": [%.17g, 0, 0], "edge2": [0, 0, %.17g],
                  "material": "grey"},
                 {"type": "disk", "center": [0, %.17g, 0], "normal": [0, -1, 0], "radius": %.17g,
                  "emission": {"spectrum": "D65", "flux": %.17g}}],
      "probes": [{"name": "floor", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
                 {"name": "look", "type": "luminance", "position": [0, %.17g, 0], "direction": [0, -1, 0],
                  "aperture": 0.2}]
    })", 0.2 * r, -50 * r, 50 * r, 100 * r, -100 * r, 2 * r, 0.5 * r, 1000 * r * r, 0.1 * r);
    const auto run = measure(json, 4096);
    check(run, 0, e, 0.0, 1e-2, fmt("floor R %g m, E on the floor", r));
    check(run, 1, luminance, 2e-7 * luminance, 1e-2, fmt("floor R %g m, luminance probe", r));
    const Image image = render(json, 256, 3, 8);
    image.expect_finite_and_non_negative(fmt("floor R %g m", r));
    check_pixel(image, 1, 1, luminance, 1e-5 * luminance, 1e-2, fmt("floor R %g m, pixel", r));
  }
}

// 2. Extreme dynamic range: a 0.53-degree sun of 100 klx at the zenith (L = E / (pi sin^2 alpha) = 1.49e9 cd/m2)
//    and a uniform environment of 1e-3 cd/m2, twelve orders of magnitude apart. Upward probe: E = 1e5 + pi 1e-3;
//    downward probe (no ground): pi 1e-3 exactly (the sun is below its horizon); luminance probes: the sun's disk
//    and the dim sky beside it.
TEST(Robustness, SunAndADimSky) {
  const char* lights = R"("lights": [{"type": "directional", "direction": [0, -1, 0], "spectrum": "D65",
                                       "illuminance": 100000, "angular_diameter": 0.53},
                                      {"type": "environment", "spectrum": "D65", "luminance": 0.001}])";
  const auto run = measure(std::string("{") + lights + R"(,
    "probes": [{"name": "up", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "down", "type": "illuminance", "position": [0, 0, 0], "normal": [0, -1, 0]},
               {"name": "sun", "type": "luminance", "position": [0, 0, 0], "direction": [0, 1, 0], "aperture": 0.1},
               {"name": "sky", "type": "luminance", "position": [0, 0, 0], "direction": [1, 0, 0], "aperture": 1}]
  })", 4096);
  const double sin_alpha = std::sin(0.265 * kPi / 180.0);
  check(run, 0, 1e5 + kPi * 1e-3, 0.0, 5e-3, "sun + dim sky, E up");
  check(run, 1, kPi * 1e-3, 0.0, 1e-2, "sun + dim sky, E down");
  check(run, 2, 1e5 / (kPi * sin_alpha * sin_alpha), 0.0, 1e-2, "sun + dim sky, L of the sun");
  check(run, 3, 1e-3, 0.0, 1e-2, "sun + dim sky, L of the sky");

  // A render of a ground (reflectance 0.5, 200 m) and a mirror sphere (which reflects the sun into some pixels)
  // under both, from 1 m up looking at the horizon: every pixel finite and non-negative; the top rows are sky
  // (1e-3 cd/m2) and the bottom-left ground pixel, away from the sphere and its shadow, 0.5 (1e5 + pi 1e-3) / pi.
  const Image image = render(std::string("{") + lights + R"(,
    "camera": {"position": [0, 1, 0], "look_at": [0, 1, -1], "up": [0, 1, 0], "fov": 60},
    "materials": {"ground": {"type": "lambert", "reflectance": 0.5}, "mirror": {"type": "mirror"}},
    "shapes": [{"type": "rectangle", "corner": [-100, 0, 100], "edge1": [200, 0, 0], "edge2": [0, 0, -200],
                "material": "ground"},
               {"type": "sphere", "center": [0.5, 0.5, -3], "radius": 0.5, "material": "mirror"}]
  })", 64, 8, 8);
  image.expect_finite_and_non_negative("sun + dim sky render");
  for (int x = 0; x < 8; ++x) check_pixel(image, x, 0, 1e-3, 0.0, 1e-2, fmt("sun + dim sky, sky pixel %g", x));
  check_pixel(image, 0, 7, 0.5 * (1e5 + kPi * 1e-3) / kPi, 0.0, 1e-2, "sun + dim sky, ground pixel");
}

// 3a. Probes exactly on a surface of a tilted plane (through the origin, normal n = (0, 0.8, 0.6), reflectance 0.5,
//     20 m wide) lit from both sides by point sources on the normal, 1000 cd at 2 s in front and 100 cd at s behind
//     (s the scale), and a uniform environment of 10 cd/m2: facing out of the front, E = 1000 / 4 + 10 pi lx; facing
//     into the surface (the probe measures the back), 100 + 10 pi lx; a luminance probe on the surface looking away
//     from it, on either side, sees the environment, 10 cd/m2. The plane must neither shadow nor light the probe
//     (the plane's own luminance, were a ray to hit it, is 0.5 E / pi, 44 or 21 cd/m2). Scales 1e-3 to 1e5 m
//     (intensities as s^2).
TEST(Robustness, ProbesOnASurfaceFacingBothWays) {
  for (double s : kScales) {
    const std::string json = fmt(R"({
      "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
      "shapes": [{"type": "rectangle", "corner": [%.17g, %.17g, %.17g], "edge1": [0, %.17g, %.17g],
                  "edge2": [%.17g, 0, 0], "material": "grey"}],)",
                                 -10 * s, 6 * s, -8 * s, -12 * s, 16 * s, 20 * s) +
                             fmt(R"(
      "lights": [{"type": "point", "position": [0, %.17g, %.17g], "spectrum": "D65", "intensity": %.17g},
                 {"type": "point", "position": [0, %.17g, %.17g], "spectrum": "D65", "intensity": %.17g},
                 {"type": "environment", "spectrum": "D65", "luminance": 10}],)",
                                 1.6 * s, 1.2 * s, 1000 * s * s, -0.8 * s, -0.6 * s, 100 * s * s) +
                             R"(
      "probes": [{"name": "front", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 0.8, 0.6]},
                 {"name": "back", "type": "illuminance", "position": [0, 0, 0], "normal": [0, -0.8, -0.6]},
                 {"name": "away", "type": "luminance", "position": [0, 0, 0], "direction": [0, 0.8, 0.6],
                  "aperture": 1},
                 {"name": "away back", "type": "luminance", "position": [0, 0, 0], "direction": [0, -0.8, -0.6],
                  "aperture": 1}]
    })";
    const auto run = measure(json, 4096);
    check(run, 0, 250.0 + 10 * kPi, 0.0, 1e-2, fmt("on-surface probe s %g m, front", s));
    check(run, 1, 100.0 + 10 * kPi, 0.0, 1e-2, fmt("on-surface probe s %g m, back", s));
    check(run, 2, 10.0, 0.0, 1e-2, fmt("on-surface probe s %g m, L away", s));
    check(run, 3, 10.0, 0.0, 1e-2, fmt("on-surface probe s %g m, L away (back)", s));
  }
}

// 3b. A camera at the centre of a closed sphere (the integrating sphere, rho 0.5, 1000 lm): every pixel sees the
//     wall, of luminance rho E / pi = rho Phi / (4 pi^2 R^2 (1 - rho)), at R = 1 mm, 1 m and 100 km (paths end by
//     Russian roulette only; none may leak out).
TEST(Robustness, CameraInsideAClosedSphere) {
  for (double r : {1e-3, 1.0, 1e5}) {
    const std::string json = fmt(R"({
      "camera": {"position": [0, 0, 0], "look_at": [0.3, 0.2, -1], "up": [0, 1, 0], "fov": 90},
      "materials": {"wall": {"type": "lambert", "reflectance": 0.5}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": %.17g, "material": "wall"}],
      "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65", "flux": 1000}]
    })", r);
    const Image image = render(json, 256, 3, 100000);
    image.expect_finite_and_non_negative(fmt("inside sphere R %g m", r));
    const double exact = 0.5 * 1000.0 / (4 * kPi * kPi * r * r * 0.5);
    for (int p = 0; p < 9; ++p)
      check_pixel(image, p % 3, p / 3, exact, 0.0, 5e-2, fmt("inside sphere R %g m, pixel %g", r, p));
  }
}

// 3c. Two coincident rectangles (the same tilted plane, overlapping, different corners and edge orders, so their
//     rounding differs) under a 1000 cd point source 2 m along the normal from the origin: at the origin E = 250 lx
//     (a probe on both surfaces), and the luminance seen there is 0.5 E / pi, by a probe (bias: 1e-5 over its cone,
//     as for one plane) and in a render from above. Either surface may be hit; neither may shadow the other.
TEST(Robustness, CoincidentRectangles) {
  const std::string json = R"({
    "camera": {"position": [0, 0.4, 0.3], "look_at": [0, 0, 0], "up": [1, 0, 0], "fov": 0.5},
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-5, 3, -4], "edge1": [0, -6, 8], "edge2": [10, 0, 0], "material": "grey"},
               {"type": "rectangle", "corner": [-3, -4.2, 5.6], "edge1": [7, 0, 0], "edge2": [0, 6.6, -8.8], "material": "grey"}],
    "lights": [{"type": "point", "position": [0, 1.6, 1.2], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "E", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 0.8, 0.6]},
               {"name": "L", "type": "luminance", "position": [0, 0.8, 0.6], "direction": [0, -0.8, -0.6], "aperture": 0.2}]
  })";
  const auto run = measure(json, 4096);
  const double luminance = 0.5 * 250.0 / kPi;
  check(run, 0, 250.0, 0.0, 1e-2, "coincident rectangles, E");
  check(run, 1, luminance, 1e-5 * luminance, 1e-2, "coincident rectangles, L probe");
  // The pixel: 0.5 m away, fov 0.5 deg over 3 pixels: x < 1.5e-3 m on the plane, E within 3.4e-6 of its value at 0.
  const Image image = render(json, 256, 3, 8);
  image.expect_finite_and_non_negative("coincident rectangles");
  check_pixel(image, 1, 1, luminance, 4e-6 * luminance, 1e-2, "coincident rectangles, pixel");
}

// 4. Extreme material parameters in the rendered white furnace (a unit sphere of the material in a uniform
//    environment of L = 100 cd/m2): every pixel finite and non-negative, at most L within 4 sigma for conserving
//    materials, exactly L for lossless dielectrics (near-vacuum ior 1.0001 and ior 4).
struct Furnace {
  double max_excess_sigma = -1e30, max_abs_sigma = 0.0, min_y = 1e30, max_y = -1e30, max_sigma = 0.0;
  bool finite = true;
};

Furnace furnace(const std::string& material, int spp) {
  const Image image = render(R"({
    "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 25},
    "materials": {"m": )" + material + R"(},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 100}]
  })", spp, 6, 64);
  Furnace f;
  for (int row = 0; row < 6; ++row)
    for (int x = 0; x < 6; ++x) {
      double xyz[3];
      image.film->xyz(x, row, xyz);
      for (double v : xyz) f.finite = f.finite && std::isfinite(v) && v >= 0.0;
      const double sigma = std::max(image.sigma(x, row), 1e-6 * 100.0);
      f.max_excess_sigma = std::max(f.max_excess_sigma, (xyz[1] - 100.0) / sigma);
      f.max_abs_sigma = std::max(f.max_abs_sigma, std::abs(xyz[1] - 100.0) / sigma);
      f.max_sigma = std::max(f.max_sigma, image.sigma(x, row));
      f.min_y = std::min(f.min_y, xyz[1]);
      f.max_y = std::max(f.max_y, xyz[1]);
    }
  std::printf("%-72s Y in [%.4f, %.4f], max excess %.2f sigma, max |dev| %.2f sigma, max sigma %.3g\n",
              material.c_str(), f.min_y, f.max_y, f.max_excess_sigma, f.max_abs_sigma, f.max_sigma);
  return f;
}

TEST(Robustness, ExtremeParametersConserveEnergy) {
  for (const char* m : {
           R"({"type": "modified_phong", "kd": 0, "ks": 1, "exponent": 10000})",
           R"({"type": "modified_phong", "kd": 0.5, "ks": 0.5, "exponent": 0})",
           R"({"type": "modified_blinn_phong", "kd": 0, "ks": 1, "exponent": 10000})",
           R"({"type": "cook_torrance", "roughness": 0.0001, "distribution": "ggx", "kd": 0.5, "ior": 1.5})",
           R"({"type": "cook_torrance", "roughness": 1, "distribution": "ggx", "kd": 0.5, "ior": 1.5})",
           R"({"type": "cook_torrance", "roughness": 0.0001, "distribution": "beckmann", "metal": "Au"})",
           R"({"type": "cook_torrance", "roughness": 1, "distribution": "beckmann", "metal": "Au"})",
           R"({"type": "conductor", "metal": "Ag", "roughness": 0.0001})"}) {
    const Furnace f = furnace(m, 64);
    EXPECT_TRUE(f.finite) << m;
    EXPECT_LT(f.max_excess_sigma, 4.0) << m;
  }
}

TEST(Robustness, ExtremeDielectricsAreLossless) {
  for (const char* m : {R"({"type": "dielectric", "ior": 1.0001})", R"({"type": "dielectric", "ior": 4})"}) {
    const Furnace f = furnace(m, 128);
    EXPECT_TRUE(f.finite) << m;
    EXPECT_LT(f.max_abs_sigma, 4.0) << m;
    // Every path returns L (only the wavelength sampling varies): a standard error of 1 % at most. Before Russian
    // roulette ignored the 1 / n^2 radiance scaling of refraction, ior 4 gave pixels of 88 to 123 with standard
    // errors up to 20 (15 of 16 paths into the glass ended, the rest carrying 16 L out), 4.1 sigma from L.
    EXPECT_LT(f.max_sigma, 1e-2 * 100.0) << m;
  }
}

}  // namespace
}  // namespace candela
