// The photon integrator on analytic cases: light that the path tracer cannot
// sample (a delta light seen through a mirror, through a glass slab) against
// exact values. Each tolerance is 4 standard errors of the estimate (over
// independent passes) plus the density estimate's bias, derived per case.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "integrators/analytic_caustics.h"
#include "integrators/integrator_plan.h"
#include "integrators/photon_integrator.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {


struct Measured {
  ProbeRun run;
  IntegratorPlan plan;
};

Measured measure_photon(const std::string& json, const PhotonMapSettings& photon, std::uint64_t passes,
                        std::uint64_t seed = 5) {
  static std::vector<std::unique_ptr<SceneDescription>> descriptions;  // probes point into their description
  descriptions.push_back(std::make_unique<SceneDescription>(parse_scene(json, "photon.json")));
  const SceneDescription& d = *descriptions.back();
  const auto scene = Scene::build(d);
  IntegratorSettings settings;
  settings.kind = IntegratorKind::photon;
  settings.photon = photon;
  settings.photon.max_depth = d.render.max_depth;
  Measured m;
  m.plan = plan_integrator(*scene, settings);
  const auto integrator = make_integrator(*scene, settings, m.plan);
  ProbeRunSettings s;
  s.samples = passes;
  s.seed = seed;
  m.run = integrator->measure(d.probes, s);
  return m;
}

void check(const ProbeRun& run, std::size_t probe, double exact, double bias, const char* what) {
  const auto& st = run.probes[probe].points[0].photopic;
  std::printf("%-34s exact %11.6g  estimate %11.6g  std_error %9.3g (%.2f %%)  passes %llu  time %.2f s\n", what,
              exact, st.mean(), st.standard_error(), 100.0 * st.standard_error() / exact,
              static_cast<unsigned long long>(st.count()), run.total_time_s);
  EXPECT_GT(st.standard_error(), 0.0) << what;
  EXPECT_LT(std::abs(st.mean() - exact), 4.0 * st.standard_error() + bias) << what << ": " << st.mean() << " vs " << exact;
}

// 1. A spot light of 1000 cd (uniform within a 10 degree cone) at (2, 2.6, 0), aimed at the mirror floor y = 0 so
//    that its reflection reaches a black plate at y = 1 facing down; the probe at the plate's centre sees the
//    mirror image of the source at (2, -2.6, 0): E = I cos(theta) / d^2 with d^2 = 2^2 + 3.6^2 = 16.96 and
//    cos(theta) = 3.6 / d, 51.5423 lx. Nothing else reaches it (the plate faces away from the source and is black).
//    The fixed-radius part of the estimate averages E over the kernel's disk: the relative bias is -(3/2) <rho^2>
//    / d^2 times the cos^3 law's curvature, with <rho^2> = r^2 / 3 for the Epanechnikov kernel: below 2e-4 here.
TEST(PhotonIntegrator, PointLightSeenInAPlaneMirror) {
  const std::string json = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-in-mirror.json");
  const double exact = test::spot_in_mirror_exact();
  PhotonMapSettings s;
  s.caustic_photons = 100'000;
  const Measured m = measure_photon(json, s, 16);
  EXPECT_TRUE(m.plan.caustic_map);
  EXPECT_FALSE(m.plan.global_map) << m.plan.global_reason;  // every non-specular surface is black
  check(m.run, 0, exact, 2e-4 * exact, "mirror image source");
}

// 2. The same spot light, 2 m above a black floor, behind a horizontal glass slab (ior 1.5, no dispersion) 0.3 m
//    thick between y = 0.5 and 0.8. On the axis, a ray leaving the source at a small angle theta meets the floor at
//    theta (D - m t (1 - 1/n)) after m passes through the glass, so E = I sum_k T_k / (D - (2k + 1) t (1 - 1/n))^2
//    with T_k = (1 - R)^2 R^(2k), R = ((n - 1) / (n + 1))^2 (normal-incidence Fresnel, exact on the axis).
//    Kernel-disk bias as in case 1 (r = 1 % of the scene's radius): below 5e-4 relative.
TEST(PhotonIntegrator, PointLightThroughAGlassSlab) {
  const std::string json = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-through-slab.json");
  const double n = 1.5, D = 2.0, R = std::pow((n - 1) / (n + 1), 2);
  const double exact = test::spot_through_slab_exact();
  PhotonMapSettings s;
  s.caustic_photons = 100'000;
  const Measured m = measure_photon(json, s, 32);
  EXPECT_TRUE(m.plan.caustic_map);
  check(m.run, 0, exact, 5e-4 * exact, "glass slab");
  // The slab's displacement is resolved: without it (the transmission alone at distance D) the value is 10 % lower.
  const double undisplaced = 1000.0 * (1 - R) / (1 + R) / (D * D);
  EXPECT_GT(std::abs(m.run.probes[0].points[0].photopic.mean() - undisplaced),
            4.0 * m.run.probes[0].points[0].photopic.standard_error());
}

// The integrating sphere through the global map runs with every other analytic probe case in
// probe_analytic_more_test.cpp (instantiated for both integrators).

}  // namespace
}  // namespace candela
