#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "imaging/firefly_statistics.h"
#include "integrators/probe_runner.h"
#include "integrators/probe_test_support.h"
#include "integrators/renderer.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

// Extreme cases (issue 11, part 3), beside robustness_test.cpp: a closed room of albedo 0.999, a tiny bright
// source, dielectric slabs of index 1.0001 and 4 through the renderer, and emitters made of sliver triangles with
// degenerate ones among them. Each check states its exact value and passes within 4 standard errors of the
// estimate plus a stated bias bound; every estimate must be finite.

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

template <typename... Args>
std::string fmt(const char* format, Args... args) {
  char buffer[4096];
  std::snprintf(buffer, sizeof buffer, format, static_cast<double>(args)...);
  return buffer;
}

ProbeRun measure(const std::string& json, std::uint64_t samples, std::uint64_t seed = 17) {
  return test::run_scene_probes(json, samples, seed, "extreme.json");
}

// |estimate - exact| < 4 sigma + bias, finite, and sigma below max_rel_sigma of the value (so the check has power).
void check(const ProbeRun& run, std::size_t probe, double exact, double bias, double max_rel_sigma,
           const std::string& what) {
  const auto& st = run.probes.at(probe).points.at(0).photopic;
  std::printf("[ figures  ] %-46s exact %12.6g  estimate %12.6g  std_error %10.3g (%.2g rel)\n", what.c_str(), exact,
              st.mean(), st.standard_error(), exact != 0 ? st.standard_error() / exact : 0.0);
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
  int width = 0, height = 0;
  double y(int x, int row) const {
    double xyz[3];
    film->xyz(x, row, xyz);
    return xyz[1];
  }
  double sigma(int x, int row) const { return film->y_standard_error(x, row); }
  std::vector<double> luminance() const {
    std::vector<double> v;
    for (int row = 0; row < height; ++row)
      for (int x = 0; x < width; ++x) v.push_back(y(x, row));
    return v;
  }
  int non_finite_or_negative() const {
    int bad = 0;
    for (int row = 0; row < height; ++row)
      for (int x = 0; x < width; ++x) {
        double xyz[3];
        film->xyz(x, row, xyz);
        for (double v : xyz)
          if (!std::isfinite(v) || v < 0.0) ++bad;
      }
    return bad;
  }
};

Image render(const std::string& json, int spp, int width, int height, int max_depth, float roulette = 1.0f) {
  const SceneDescription d = parse_scene(json, "extreme.json");
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, width, height);
  Image image{std::make_unique<Film>(width, height), width, height};
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = max_depth;
  s.tracer.roulette_threshold = roulette;
  s.seed = 23;
  s.threads = 0;
  render_image(*scene, camera, s, *image.film, {});
  EXPECT_EQ(image.film->non_finite_samples(), 0u);
  return image;
}

void check_pixel(const Image& image, int x, int row, double exact, double bias, double max_rel_sigma,
                 const std::string& what) {
  const double y = image.y(x, row), sigma = image.sigma(x, row);
  std::printf("[ figures  ] %-46s exact %12.6g  pixel    %12.6g  std_error %10.3g (%.2g rel)\n", what.c_str(), exact, y,
              sigma, sigma / exact);
  ASSERT_TRUE(std::isfinite(y)) << what;
  EXPECT_LT(std::abs(y - exact), 4.0 * sigma + bias) << what << ": " << y << " vs " << exact;
  EXPECT_LT(sigma, max_rel_sigma * exact) << what;
}

// ---------------------------------------------------------------------------------------------------------------
// 1. A closed room of albedo 0.999.

// 1a. An integrating sphere (R = 1 m, Lambert rho = 0.999) with an isotropic 1000 lm source at its centre. Every
//     bounce spreads the flux uniformly over the wall (the sphere's configuration factor is uniform), so the wall
//     illuminance is E0 sum_k rho^k with E0 = Phi / (4 pi R^2): E0 / (1 - rho) = 1000 E0 with unlimited depth, and
//     E0 (1 - rho^(d + 1)) / (1 - rho) when paths stop after d scattering events (the probe point is not one: its
//     next-event estimate is the direct term, and the wall its cosine-sampled ray reaches is event 1, so d = 1 gives
//     E0 (1 + rho); measured: 159.075 for exact 159.075 at d = 1). The estimator reaches the 1000-fold sum only through Russian roulette
//     (paths of ~3000 bounces at the probes' threshold 0.1); it must stay unbiased with a finite variance.
TEST(ExtremeCases, ClosedSphereOfAlbedo0999) {
  const double rho = 0.999, e0 = 1000.0 / (4 * kPi);
  for (int depth : {1000000, 500, 2, 1}) {
    const std::string json = fmt(R"({
      "render": {"max_depth": %.17g},
      "materials": {"wall": {"type": "lambert", "reflectance": 0.999}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}],
      "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "E", "flux": 1000}],
      "probes": [{"name": "wall", "type": "illuminance", "position": [0, -1, 0], "normal": [0, 1, 0]},
                 {"name": "oblique", "type": "illuminance", "position": [0.48, 0.6, 0.64], "normal": [-0.48, -0.6, -0.64]}]
    })", depth);
    const auto run = measure(json, 256);
    const double sum = (1.0 - std::pow(rho, depth + 1.0)) / (1.0 - rho);
    check(run, 0, e0 * sum, 0.0, 1e-2, fmt("rho 0.999 sphere, depth %g, wall", depth));
    check(run, 1, e0 * sum, 0.0, 1e-2, fmt("rho 0.999 sphere, depth %g, oblique wall", depth));
  }
}

// 1b. Closed rooms whose every wall emits L_e = 1 cd/m2 (both sides) and reflects rho = 0.999: the radiance is
//     uniform, L = L_e / (1 - rho) = 1000 cd/m2 in every direction at every point inside, so a luminance probe reads
//     1000 and an illuminance probe 1000 pi, wherever they are. A sphere (its emission sampled from inside) and a box
//     of six rectangles meeting at their edges (a path leaking through an edge would lose the rest of its series).
TEST(ExtremeCases, ClosedEmissiveRoomsOfAlbedo0999) {
  const std::string walls = R"("materials": {"wall": {"type": "lambert", "reflectance": 0.999}},
      "render": {"max_depth": 1000000},
      "probes": [{"name": "L", "type": "luminance", "position": [0.1, 0.2, -0.3], "direction": [0.3, -0.5, 0.8],
                  "aperture": 5},
                 {"name": "E", "type": "illuminance", "position": [-0.2, 0.1, 0.25], "normal": [0, 0.6, 0.8]}],)";
  const std::string emission = R"("emission": {"spectrum": "D65", "luminance": 1, "two_sided": true})";
  const std::string sphere = "{" + walls + R"(
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall", )" + emission + "}]}";
  std::string box = "{" + walls + R"(
      "shapes": [)";
  // The unit box [-1, 1]^3, each face a rectangle with its normal pointing in.
  const char* faces[] = {
      R"("corner": [-1, -1, -1], "edge1": [0, 0, 2], "edge2": [2, 0, 0])",   // floor, normal +y
      R"("corner": [-1, 1, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2])",    // ceiling, -y
      R"("corner": [-1, -1, -1], "edge1": [0, 2, 0], "edge2": [0, 0, 2])",   // x = -1, +x
      R"("corner": [1, -1, -1], "edge1": [0, 0, 2], "edge2": [0, 2, 0])",    // x = 1, -x
      R"("corner": [-1, -1, -1], "edge1": [2, 0, 0], "edge2": [0, 2, 0])",   // z = -1, +z
      R"("corner": [-1, -1, 1], "edge1": [0, 2, 0], "edge2": [2, 0, 0])"};   // z = 1, -z
  for (int i = 0; i < 6; ++i)
    box += std::string(i ? ", " : "") + R"({"type": "rectangle", )" + faces[i] + R"(, "material": "wall", )" +
           emission + "}";
  box += "]}";
  for (const auto& [name, json] : {std::pair{"sphere", sphere}, std::pair{"box", box}}) {
    const auto run = measure(json, 128);
    check(run, 0, 1000.0, 0.0, 2e-2, fmt("emissive room rho 0.999, L") + " (" + name + ")");
    check(run, 1, 1000.0 * kPi, 0.0, 2e-2, fmt("emissive room rho 0.999, E") + " (" + name + ")");
  }
  // The box through the renderer: a camera inside (roulette threshold 1, as images use) sees 1000 cd/m2 in every
  // pixel. Paths are ~1000 bounces of geometric length: a relative standard error ~1 per path, so ~7 % per pixel at
  // 256 spp (measured 4-5 % at 512).
  const std::string box_camera = box.substr(0, box.size() - 1) +
                                 R"(, "camera": {"position": [0.2, -0.1, 0.3], "look_at": [1, 0.3, -0.4], "up": [0, 1, 0], "fov": 100}})";
  const Image image = render(box_camera, 256, 2, 2, 1000000);
  EXPECT_EQ(image.non_finite_or_negative(), 0);
  for (int p = 0; p < 4; ++p) check_pixel(image, p % 2, p / 2, 1000.0, 0.0, 0.1, fmt("emissive box rho 0.999, pixel %g", p));
}

// ---------------------------------------------------------------------------------------------------------------
// 2. A tiny bright source: a sphere of radius 1e-5 m emitting 1e6 lm (L = Phi / (4 pi^2 r^2) = 2.5e14 cd/m2), 2 m
//    above the floor of a closed 6 x 3 x 6 m room. With black walls (reflectance 0) the illuminance is the inverse
//    square law exactly: a uniform sphere fully above a probe's horizon gives E = Phi cos(theta) / (4 pi d^2).
std::string tiny_source_room(double wall_reflectance) {
  return fmt(R"({
    "camera": {"position": [0, 1.5, 2.9], "look_at": [0, 1.0, 0], "up": [0, 1, 0], "fov": 60},
    "materials": {"wall": {"type": "lambert", "reflectance": %.17g}},
    "shapes": [
      {"type": "rectangle", "corner": [-3, 0, -3], "edge1": [0, 0, 6], "edge2": [6, 0, 0], "material": "wall"},
      {"type": "rectangle", "corner": [-3, 3, -3], "edge1": [6, 0, 0], "edge2": [0, 0, 6], "material": "wall"},
      {"type": "rectangle", "corner": [-3, 0, -3], "edge1": [0, 3, 0], "edge2": [0, 0, 6], "material": "wall"},
      {"type": "rectangle", "corner": [3, 0, -3], "edge1": [0, 0, 6], "edge2": [0, 3, 0], "material": "wall"},
      {"type": "rectangle", "corner": [-3, 0, -3], "edge1": [6, 0, 0], "edge2": [0, 3, 0], "material": "wall"},
      {"type": "rectangle", "corner": [-3, 0, 3], "edge1": [0, 3, 0], "edge2": [6, 0, 0], "material": "wall"},
      {"type": "sphere", "center": [0, 2, 0], "radius": 1e-5, "emission": {"spectrum": "D65", "flux": 1000000}}],
    "probes": [{"name": "below", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "floor", "type": "illuminance", "position": [1.5, 0, 0], "normal": [0, 1, 0]},
               {"name": "corner", "type": "illuminance", "position": [-2.5, 0, 2.5], "normal": [0, 1, 0]},
               {"name": "wall", "type": "illuminance", "position": [3, 2, 0], "normal": [-1, 0, 0]},
               {"name": "ceiling", "type": "illuminance", "position": [1, 3, -1], "normal": [0, -1, 0]},
               {"name": "near", "type": "illuminance", "position": [0, 1.99, 0], "normal": [0, 1, 0]},
               {"name": "away", "type": "illuminance", "position": [0, 1, 0], "normal": [0, -1, 0]}]
  })", wall_reflectance);
}

TEST(ExtremeCases, TinyBrightSourceFollowsTheInverseSquareLaw) {
  const double phi = 1e6;
  const auto e = [&](double dx, double dy, double dz, double cos_theta) {
    return phi * cos_theta / (4 * kPi * (dx * dx + dy * dy + dz * dz));
  };
  const auto run = measure(tiny_source_room(0.0), 1024);
  check(run, 0, e(0, 2, 0, 1.0), 0.0, 1e-2, "tiny source, floor below");
  check(run, 1, e(1.5, 2, 0, 2.0 / 2.5), 0.0, 1e-2, "tiny source, floor 1.5 m off");
  const double dc = std::sqrt(2 * 2.5 * 2.5 + 4.0);
  check(run, 2, e(2.5, 2, 2.5, 2.0 / dc), 0.0, 1e-2, "tiny source, floor corner");
  check(run, 3, e(3, 0, 0, 1.0), 0.0, 1e-2, "tiny source, wall");
  check(run, 4, e(1, 1, 1, 1.0 / std::sqrt(3.0)), 0.0, 1e-2, "tiny source, ceiling");
  // 1 cm below the source (1000 radii): still a sphere fully above the horizon, E = Phi / (4 pi d^2) exactly.
  check(run, 5, e(0, 0.01, 0, 1.0), 0.0, 1e-2, "tiny source, 1 cm below, facing it");
  check(run, 6, 0.0, 0.0, 0.0, "tiny source, facing away (black room)");
}

// The same room with walls of reflectance 0.5, rendered: no NaN or negative value, and the firefly statistic of the
// image (max / median and 99.9th percentile / median of pixel Y) bounded. Measured at 48x32, 16 spp, seed 23:
// max / median 2.478, p99.9 / median 2.474 (median Y 2180 cd/m2): the brightest pixels are the floor under the
// source, no fireflies; bounds 5, about 2x. The source is out of the camera's view,
// so a firefly could only come from a path that finds the 2.5e14 cd/m2 sphere by BSDF sampling (MIS weight ~0).
TEST(ExtremeCases, TinyBrightSourceImageHasBoundedFireflies) {
  const Image image = render(tiny_source_room(0.5), 16, 48, 32, 16);
  EXPECT_EQ(image.non_finite_or_negative(), 0);
  const FireflyStatistics f = firefly_statistics(image.luminance());
  ASSERT_TRUE(f.max_over_median && f.p999_over_median);
  std::printf("[ figures  ] tiny source room 48x32 16 spp: median Y %.4g cd/m2, max / median %.4g, p99.9 / median %.4g\n",
              f.median, *f.max_over_median, *f.p999_over_median);
  EXPECT_LT(*f.max_over_median, 5.0);
  EXPECT_LT(*f.p999_over_median, 5.0);
}

// ---------------------------------------------------------------------------------------------------------------
// 5. Dielectric slabs of index 1.0001 and 4 through the renderer: a 0.5 m slab (a closed box of six rectangles, normals
//    out) 1 m in front of a luminance probe looking along its normal. Behind it a large emitter of 100 cd/m2
//    ("back"), or behind the probe one facing the slab ("front"). At normal incidence one interface reflects
//    R = ((n - 1) / (n + 1))^2; the slab, summing its incoherent internal reflections, transmits (1 - R) / (1 + R) and
//    reflects 2 R / (1 + R): R + T = 1. n = 4: T = 0.470588, R_slab = 0.529412. n = 1.0001: T = 1 - 5e-9 (the
//    reflection, 5e-7 cd/m2, is beyond 16384 samples: each reflects with probability 2.5e-9, so it is not checked).
//    Bias: the 0.2-degree cone changes R by < 1e-5 relative.
std::string slab(double n, bool back) {
  const std::string emitter =
      back ? R"({"type": "rectangle", "corner": [-200, -200, -3], "edge1": [400, 0, 0], "edge2": [0, 400, 0],
                 "emission": {"spectrum": "D65", "luminance": 100}})"
           : R"({"type": "rectangle", "corner": [-200, -200, 1], "edge1": [0, 400, 0], "edge2": [400, 0, 0],
                 "emission": {"spectrum": "D65", "luminance": 100}})";
  return fmt(R"({
    "render": {"max_depth": 1000},
    "materials": {"glass": {"type": "dielectric", "ior": %.17g}},)", n) + R"(
    "shapes": [
      {"type": "rectangle", "corner": [-50, -50, -1], "edge1": [100, 0, 0], "edge2": [0, 100, 0], "material": "glass"},
      {"type": "rectangle", "corner": [-50, -50, -1.5], "edge1": [0, 100, 0], "edge2": [100, 0, 0], "material": "glass"},
      {"type": "rectangle", "corner": [-50, -50, -1.5], "edge1": [0, 0, 0.5], "edge2": [0, 100, 0], "material": "glass"},
      {"type": "rectangle", "corner": [50, -50, -1.5], "edge1": [0, 100, 0], "edge2": [0, 0, 0.5], "material": "glass"},
      {"type": "rectangle", "corner": [-50, -50, -1.5], "edge1": [100, 0, 0], "edge2": [0, 0, 0.5], "material": "glass"},
      {"type": "rectangle", "corner": [-50, 50, -1.5], "edge1": [0, 0, 0.5], "edge2": [100, 0, 0], "material": "glass"},
      )" + emitter + R"(],
    "probes": [{"name": "L", "type": "luminance", "position": [0, 0, 0], "direction": [0, 0, -1], "aperture": 0.2}]
  })";
}

TEST(ExtremeCases, DielectricSlabsTransmitAndReflectTheirFresnelShare) {
  for (double n : {4.0, 1.0001}) {
    const double nf = static_cast<double>(static_cast<float>(n));
    const double r = (nf - 1) * (nf - 1) / ((nf + 1) * (nf + 1));
    const double t_slab = (1 - r) / (1 + r), r_slab = 2 * r / (1 + r);
    const auto back = measure(slab(n, true), 16384);
    check(back, 0, 100.0 * t_slab, 1e-5 * 100.0, 2e-2, fmt("slab n %g, transmitted", n));
    if (n == 4.0) {
      const auto front = measure(slab(n, false), 16384);
      check(front, 0, 100.0 * r_slab, 1e-5 * 100.0, 2e-2, fmt("slab n %g, reflected", n));
      const auto& tb = back.probes[0].points[0].photopic;
      const auto& tf = front.probes[0].points[0].photopic;
      const double sum = tb.mean() + tf.mean();
      const double sigma = std::hypot(tb.standard_error(), tf.standard_error());
      std::printf("[ figures  ] slab n 4: R + T = %.5f +- %.2g (of 100 cd/m2)\n", sum / 100.0, sigma / 100.0);
      EXPECT_LT(std::abs(sum - 100.0), 4.0 * sigma + 2e-5 * 100.0);
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// 7. Degenerate and sliver triangles. An emissive mesh: a 1 m x 1e-6 m strip as two slivers of aspect ratio 1e6 (in
//    the plane z = 0, normal +z), plus a collinear triangle and one with a repeated vertex; flux 1000 lm for the whole
//    shape. The zero-area triangles are dropped with a warning naming the scene file, the shape and the triangle; the
//    slivers emit the whole flux. A probe 10 m above the strip's centre facing it: for a line source of length a and
//    luminance L = Phi / (pi A), E = L w integral of d^2 / (d^2 + x^2)^2 dx = Phi / (pi a) [x / (d^2 + x^2) +
//    atan(x / d) / d] at x = a / 2 (0.17 % below the point-source Phi / (pi d^2)).
const char* kSliverMesh = R"({
    "camera": {"position": [0, -2, 3], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 60},
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [
      {"type": "mesh", "positions": [-0.5, 0, 0,  0.5, 0, 0,  0.5, 1e-6, 0,  -0.5, 1e-6, 0,  0, 0, 0],
       "indices": [0, 1, 2,  0, 2, 3,  0, 4, 1,  2, 2, 3],
       "emission": {"spectrum": "D65", "flux": 1000}},
      {"type": "mesh", "positions": [-5, -5, -0.5,  5, -5, -0.5,  5, -4.99999, -0.5,  -5, 5, -0.5,  5, 5, -0.5],
       "indices": [0, 1, 2,  0, 2, 4,  0, 4, 3],
       "material": "grey"}],
    "probes": [{"name": "above", "type": "illuminance", "position": [0, 5e-7, 10], "normal": [0, 0, -1]},
               {"name": "floor", "type": "illuminance", "position": [0, 0, -0.5], "normal": [0, 0, 1]}]
  })";

TEST(ExtremeCases, SliverEmitterEmitsItsExactFluxAndZeroAreaTrianglesAreNamed) {
  const SceneDescription d = parse_scene(kSliverMesh, "slivers.json");
  const auto scene = Scene::build(d);
  const auto& w = scene->warnings();
  ASSERT_EQ(w.size(), 2u);
  for (const auto& msg : w) {
    EXPECT_NE(msg.find("slivers.json: shapes[0]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("zero area"), std::string::npos) << msg;
  }
  EXPECT_NE(w[0].find("triangle 2"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("triangle 3"), std::string::npos) << w[1];

  const double phi = 1000.0, a = 1.0, dist = 10.0, x = a / 2;
  const double exact = phi / (kPi * a) * (x / (dist * dist + x * x) + std::atan(x / dist) / dist);
  const auto run = measure(kSliverMesh, 4096);
  check(run, 0, exact, 0.0, 2e-3, "sliver strip, E 10 m above");
  // The floor 0.5 m below the strip faces its back (emission leaves +z only): nothing but what the floor sends back
  // to itself (nothing: a plane) reaches it.
  check(run, 1, 0.0, 0.0, 0.0, "sliver strip, floor behind it");
  // A render: every pixel finite, including the sliver floor triangle (aspect 1e6) and the emitter's slivers.
  const Image image = render(kSliverMesh, 16, 16, 16, 8);
  EXPECT_EQ(image.non_finite_or_negative(), 0);
}

// A mesh of only zero-area triangles is an error naming the file, the shape and what was expected.
TEST(ExtremeCases, AllDegenerateMeshIsAnErrorNamingTheFileAndShape) {
  const char* json = R"({
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "mesh", "positions": [0, 0, 0,  1, 0, 0,  2, 0, 0], "indices": [0, 1, 2,  1, 1, 2],
                "material": "grey"}]
  })";
  try {
    const SceneDescription d = parse_scene(json, "degenerate.json");
    (void)Scene::build(d);
    ADD_FAILURE() << "expected a SceneError";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    std::printf("[ figures  ] %s\n", m.c_str());
    EXPECT_NE(m.find("degenerate.json: shapes[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("zero area"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace candela
