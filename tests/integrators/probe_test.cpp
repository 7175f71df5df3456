#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "integrators/probe_test_support.h"

// The analytic probe cases, each through both integrators (make_integrator + Integrator::measure): the path tracer
// with the samples, seed and tolerances these cases always had; the photon integrator with its own pass count
// (ProbeRunSettings::samples counts its passes, each averaging PhotonMapSettings::probe_samples next-event and gather
// sub-samples at the pass's wavelengths) and 4 of its own standard errors (the spread over passes).
//
// None of these scenes gets a photon map (expect_no_photon_maps: no specular surface, so no caustic map, and no
// surface that could reflect light diffusely twice, so no global map): the photon integrator's estimate is then
// next-event estimation to every light at an illuminance probe, and the cone traced like a camera path (emission
// seen, next-event estimation at the first diffuse point) at a luminance probe, both unbiased, so no bias is added.
// A pass without maps costs the probe_samples next-event estimates per point, so 1024 passes take a few hundredths of
// a second; the per-pass noise is mostly that of the pass's single set of wavelengths (the same as one path-tracer
// sample's), so every precision requirement of the path tracer is met unchanged at 1024 passes.

namespace candela {
namespace {

using test::ProbeAnalytic;

constexpr double kPi = std::numbers::pi;

INSTANTIATE_TEST_SUITE_P(Integrators, ProbeAnalytic,
                         testing::Values(IntegratorKind::path, IntegratorKind::photon, IntegratorKind::sppm),
                         [](const testing::TestParamInfo<IntegratorKind>& param) {
                           return std::string(param.param == IntegratorKind::photon ? "Photon"
                                              : param.param == IntegratorKind::sppm ? "Sppm"
                                                                                     : "Path");
                         });

// Seed 11 as always; samples are the path tracer's samples per point or the photon integrator's passes.
test::IntegratorProbeRun measure(const std::string& json, IntegratorKind kind, std::uint64_t samples,
                                 const PhotonMapSettings& photon = {}) {
  return test::measure_scene_probes(json, kind, samples, 11, "probes.json", photon);
}

// |estimate - exact| < 4 std_error + bias, and std_error < max_relative_sigma * exact.
void expect_within_4_sigma(const test::IntegratorProbeRun& m, const RunningStatistics& st, double exact,
                           double max_relative_sigma, const std::string& what, double bias = 0.0) {
  std::printf("%-6s %-28s exact %12.6g  estimate %12.6g  std_error %10.3g  samples %8llu  time %.3f s%s\n",
              to_string(m.plan.kind).c_str(), what.c_str(), exact, st.mean(),
              st.standard_error(), static_cast<unsigned long long>(st.count()), m.seconds, test::photon_maps(m).c_str());
  EXPECT_LT(std::abs(st.mean() - exact), 4.0 * st.standard_error() + bias) << what << ": " << st.mean() << " vs "
                                                                           << exact << " +- " << st.standard_error();
  EXPECT_LT(st.standard_error(), max_relative_sigma * exact) << what;
}

// 1. An isotropic point source of I cd at height h: E = I cos(theta) / d^2 = I h / d^3 (the cos^3 law).
TEST_P(ProbeAnalytic, PointSourceCosineCubedLaw) {
  const auto m = measure(R"({
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "foot", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "off", "type": "illuminance", "position": [1.5, 0, 0], "normal": [0, 1, 0]},
               {"name": "far", "type": "illuminance", "position": [0, 0, -4], "normal": [0, 1, 0]}]
  })", kind(), samples(4096, 1024));
  test::expect_no_photon_maps(m);
  expect_within_4_sigma(m, m.run.probes[0].points[0].photopic, 1000.0 / 4.0, 5e-3, "foot");
  expect_within_4_sigma(m, m.run.probes[1].points[0].photopic, 1000.0 * 2.0 / std::pow(6.25, 1.5), 5e-3, "off");
  expect_within_4_sigma(m, m.run.probes[2].points[0].photopic, 1000.0 * 2.0 / std::pow(20.0, 1.5), 5e-3, "far");
}

// 2. A Lambertian disk of luminance L, radius r, coaxial and parallel at distance h: E = pi L r^2 / (h^2 + r^2).
TEST_P(ProbeAnalytic, CoaxialDisk) {
  const auto m = measure(R"({
    "shapes": [{"type": "disk", "center": [0, 1.5, 0], "normal": [0, -1, 0], "radius": 0.5,
                "emission": {"spectrum": "D65", "luminance": 1000}}],
    "probes": [{"name": "axis", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(m);
  expect_within_4_sigma(m, m.run.probes[0].points[0].photopic, kPi * 1000.0 * 0.25 / (2.25 + 0.25), 1e-2, "disk");
}

// 3. A Lambertian rectangle a x b of luminance L parallel to the probe plane at height c, probe under a
//    corner: E = pi L F with the configuration factor of a differential area to a parallel rectangle,
//    F = 1/(2 pi) [A/sqrt(1+A^2) atan(B/sqrt(1+A^2)) + B/sqrt(1+B^2) atan(A/sqrt(1+B^2))], A = a/c, B = b/c.
//    And a perpendicular case checked against an independent quadrature of L cos cos / d^2 over the rectangle.
TEST_P(ProbeAnalytic, RectangleParallelAndPerpendicular) {
  const auto m = measure(R"({
    "shapes": [{"type": "rectangle", "corner": [0, 1, 0], "edge1": [0.8, 0, 0], "edge2": [0, 0, 1.2],
                "emission": {"spectrum": "D65", "luminance": 500}}],
    "probes": [{"name": "corner", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "wall", "type": "illuminance", "position": [-0.5, 0.4, 0.6], "normal": [1, 0, 0]}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(m);
  const double a = 0.8, b = 1.2, c = 1.0, A = a / c, B = b / c;
  const double f = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                    B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) / (2 * kPi);
  expect_within_4_sigma(m, m.run.probes[0].points[0].photopic, kPi * 500.0 * f, 1e-2, "parallel corner");
  // Quadrature: the rectangle y = 1, x in [0, 0.8], z in [0, 1.2], emitting downward; receiver at (-0.5, 0.4, 0.6) facing +x.
  double e = 0.0;
  const int n = 800;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) / n * 0.8, z = (j + 0.5) / n * 1.2;
      const double dx = x + 0.5, dy = 1.0 - 0.4, dz = z - 0.6;
      const double d2 = dx * dx + dy * dy + dz * dz, d = std::sqrt(d2);
      e += 500.0 * (dx / d) * (dy / d) / d2 * (0.8 / n) * (1.2 / n);
    }
  expect_within_4_sigma(m, m.run.probes[1].points[0].photopic, e, 1e-2, "perpendicular");
}

// Indirect light through the hemisphere ray, and the sky: a probe under a uniform environment of
// luminance L sees E = pi L; a luminance probe looking at an emitting disk sees its luminance.
TEST_P(ProbeAnalytic, EnvironmentAndLuminance) {
  const auto m = measure(R"({
    "shapes": [{"type": "disk", "center": [0, 0, -5], "normal": [0, 0, 1], "radius": 1,
                "emission": {"spectrum": {"blackbody": 3000}, "luminance": 2000}}],
    "lights": [{"type": "environment", "spectrum": "D65", "luminance": 40}],
    "probes": [{"name": "up", "type": "illuminance", "position": [0, -3, 0], "normal": [0, -1, 0], "scotopic": true},
               {"name": "disk", "type": "luminance", "position": [0, 0, 0], "direction": [0, 0, -1], "aperture": 1}]
  })", kind(), samples(8192, 1024));
  test::expect_no_photon_maps(m);
  // Facing down, away from the disk (which lies above the probe's plane): only the sky, E = pi L.
  expect_within_4_sigma(m, m.run.probes[0].points[0].photopic, kPi * 40.0, 1e-2, "environment");
  EXPECT_GT(m.run.probes[0].points[0].scotopic.mean(), 0.0);
  expect_within_4_sigma(m, m.run.probes[1].points[0].photopic, 2000.0, 1e-2, "luminance");
}

// A probe lying exactly on a surface measures what arrives at that surface (it is not shadowed by it),
// and the grid's points are its cell centres.
TEST_P(ProbeAnalytic, ProbeOnASurfaceAndGrid) {
  const auto m = measure(R"({
    "materials": {"black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "black"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "intensity": 1000}],
    "probes": [{"name": "on", "type": "illuminance", "position": [0.3, 0, 0.2], "normal": [0, 1, 0]},
               {"name": "grid", "type": "illuminance_grid", "corner": [-1, 0, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2],
                "counts": [2, 2], "normal": [0, 1, 0]}]
  })", kind(), samples(2048, 1024));
  test::expect_no_photon_maps(m);
  const double d2 = 4.0 + 0.09 + 0.04;
  expect_within_4_sigma(m, m.run.probes[0].points[0].photopic, 1000.0 * 2.0 / std::pow(d2, 1.5), 5e-3, "on surface");
  ASSERT_EQ(m.run.probes[1].points.size(), 4u);
  EXPECT_FLOAT_EQ(m.run.probes[1].points[0].position.x, -0.5f);
  EXPECT_FLOAT_EQ(m.run.probes[1].points[3].position.z, 0.5f);
  const double corner = 1000.0 * 2.0 / std::pow(4.5, 1.5);
  for (const auto& p : m.run.probes[1].points) expect_within_4_sigma(m, p.photopic, corner, 5e-3, "grid cell");
}

}  // namespace
}  // namespace candela
