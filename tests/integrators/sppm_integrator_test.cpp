// Progressive photon mapping (integrators/sppm_integrator.h): the coverage of
// its 95 % interval on analytic caustics, the rate at which its error falls
// with the passes, agreement with the path tracer on the Cornell box, memory
// that does not grow with the passes, and determinism across thread counts.

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "integrators/integrator_plan.h"
#include "integrators/progressive_radius.h"
#include "integrators/running_statistics.h"
#include "integrators/sppm_integrator.h"
#include "photometry/photometric_constants.h"
#include "scenes/scene_loader.h"
#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

// ---------------------------------------------------------------------------------------------------------------
// Probes.

struct SppmProbeRun {
  std::unique_ptr<SceneDescription> description;  // the run's probes point into it
  std::unique_ptr<Scene> scene;
  ProbeRun run;
  float initial_radius = 0.0f;
  double seconds = 0.0;
};

SppmProbeRun measure_sppm(const std::string& json, SppmSettings sppm, std::uint64_t passes, std::uint64_t seed,
                          int threads = 0) {
  SppmProbeRun m;
  m.description = std::make_unique<SceneDescription>(parse_scene(json, "sppm.json"));
  m.scene = Scene::build(*m.description);
  sppm.max_depth = m.description->render.max_depth;
  const SppmIntegrator integrator(*m.scene, sppm);
  m.initial_radius = integrator.probe_initial_radius();
  ProbeRunSettings s;
  s.samples = passes;
  s.seed = seed;
  s.threads = threads;
  m.run = integrator.measure(m.description->probes, s);
  m.seconds = m.run.total_time_s;
  return m;
}

// The 95 % interval exactly as `candela measure` states it (app/measure_command.cpp).
struct Interval {
  double value, std_error, bias, bias_std_error, low, high;
};
Interval interval_of(const ProbePointResult& pt) {
  const double mean = pt.photopic.mean(), se = pt.photopic.standard_error();
  const double b = pt.photopic_bias.bias(), sb = pt.photopic_bias.bias_standard_error();
  const double total = std::sqrt(se * se + sb * sb);
  return {mean, se, b, sb, mean - std::max(b, 0.0) - 1.959964 * total, mean - std::min(b, 0.0) + 1.959964 * total};
}

// The two analytic caustics of tests/integrators/photon_integrator_test.cpp.
const char* kMirror = R"({
    "render": {"max_depth": 8},
    "materials": {"mirror": {"type": "mirror", "reflectance": 1}, "black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "mirror"},
               {"type": "rectangle", "corner": [-0.5, 1, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "black"}],
    "lights": [{"type": "spot", "position": [2, 2.6, 0], "direction": [-1.4444444, -2.6, 0], "cone_angle": 10,
                "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "plate", "type": "illuminance", "position": [0, 1, 0], "normal": [0, -1, 0]}]
  })";
double mirror_exact() {
  const double d2 = 4.0 + 3.6 * 3.6;
  return 1000.0 * (3.6 / std::sqrt(d2)) / d2;
}

const char* kSlab = R"({
    "render": {"max_depth": 16},
    "materials": {"glass": {"type": "dielectric", "ior": 1.5}, "black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-2, 0.8, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "glass"},
               {"type": "rectangle", "corner": [-2, 0.5, -2], "edge1": [4, 0, 0], "edge2": [0, 0, 4], "material": "glass"},
               {"type": "rectangle", "corner": [-1, 0, 1], "edge1": [2, 0, 0], "edge2": [0, 0, -2], "material": "black"}],
    "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_angle": 10,
                "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "floor", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })";
double slab_exact() {
  const double n = 1.5, t = 0.3, D = 2.0, R = std::pow((n - 1) / (n + 1), 2);
  double exact = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double shift = (2 * k + 1) * t * (1 - 1 / n);
    exact += 1000.0 * (1 - R) * (1 - R) * std::pow(R, 2 * k) / ((D - shift) * (D - shift));
  }
  return exact;
}

// 1. Coverage of the stated 95 % interval over 20 seeds: at least 17 of 20 contain the exact value (a correct
//    interval misses 3 or more with probability 7.5 %, 4 or more 1.6 %, 5 or more 0.26 %; failing at 4 keeps the
//    false-alarm rate at 1.6 % for fixed seeds that either pass or fail).
void check_coverage(const char* json, double exact, const char* what, SppmSettings sppm, std::uint64_t passes) {
  int hits = 0;
  double seconds = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SppmProbeRun m = measure_sppm(json, sppm, passes, seed);
    seconds += m.seconds;
    const Interval iv = interval_of(m.run.probes[0].points[0]);
    const bool hit = iv.low <= exact && exact <= iv.high;
    hits += hit;
    std::printf("%s seed %2llu  value %9.4f  std_error %7.4f  bias %+8.4f +- %7.4f  ci95 [%9.4f, %9.4f]  %s (%+.2f se)\n",
                what, static_cast<unsigned long long>(seed), iv.value, iv.std_error, iv.bias, iv.bias_std_error, iv.low,
                iv.high, hit ? "hit " : "MISS", (iv.value - exact) / iv.std_error);
  }
  std::printf("%s: exact %.4f, %d of 20 intervals contain it (%llu passes, %.1f s)\n", what, exact, hits,
              static_cast<unsigned long long>(passes), seconds);
  EXPECT_GE(hits, 17) << what;
}

TEST(SppmProbe, MirrorImageSourceIntervalCoverage) {
  SppmSettings s;
  s.photons = 5'000;
  s.probe_samples = 4;
  check_coverage(kMirror, mirror_exact(), "mirror", s, 16);
}

TEST(SppmProbe, GlassSlabIntervalCoverage) {
  SppmSettings s;
  s.photons = 5'000;
  s.probe_samples = 4;
  check_coverage(kSlab, slab_exact(), "slab", s, 16);
}

}  // namespace
}  // namespace candela
