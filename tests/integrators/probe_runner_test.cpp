// The relative-error stop rule: every point ends within the requested
// relative standard error, without running far past it (the batches follow
// the predicted need once the variance estimate allows), and the run is the
// same whatever the thread count.

#include "integrators/probe_runner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenes/scene_loader.h"

namespace candela {
namespace {

// An integrating sphere (rho = 0.8) lit by a point source, two probes on its
// wall: a noisy estimate (the path length varies), cheap enough for 0.2 %.
const char* kSphere = R"({
  "materials": {"wall": {"type": "lambert", "reflectance": 0.8}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}],
  "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65", "flux": 1000}],
  "probes": [{"name": "floor", "type": "illuminance", "position": [0, -1, 0], "normal": [0, 1, 0]},
             {"name": "wall", "type": "illuminance", "position": [1, 0, 0], "normal": [-1, 0, 0]}]})";

ProbeRun run(const Scene& scene, const SceneDescription& d, int threads) {
  ProbeRunSettings s;
  s.samples = 64;
  s.rel_error = 0.002;
  s.seed = 5;
  s.threads = threads;
  s.tracer.max_depth = 100000;
  return run_probes(scene, d.probes, s);
}

TEST(ProbeRunner, RelativeErrorIsMetWithoutOvershooting) {
  const SceneDescription d = parse_scene(kSphere, "sphere.json");
  const auto scene = Scene::build(d);
  const ProbeRun r = run(*scene, d, 2);
  EXPECT_TRUE(r.converged);
  for (const auto& p : r.probes) {
    const RunningStatistics& st = p.points[0].photopic;
    const double rel = st.standard_error() / st.mean();
    EXPECT_LE(rel, 0.002);
    // Doubling batches alone can stop anywhere down to 0.14 % (twice the samples needed).
    EXPECT_GT(rel, 0.0016) << st.count() << " samples";
  }
}

TEST(ProbeRunner, RelativeErrorRunIsTheSameOnOneAndTwoThreads) {
  const SceneDescription d = parse_scene(kSphere, "sphere.json");
  const auto scene = Scene::build(d);
  const ProbeRun a = run(*scene, d, 1), b = run(*scene, d, 2);
  for (std::size_t i = 0; i < a.probes.size(); ++i) {
    EXPECT_EQ(a.probes[i].points[0].photopic.count(), b.probes[i].points[0].photopic.count());
    EXPECT_EQ(a.probes[i].points[0].photopic.mean(), b.probes[i].points[0].photopic.mean());
  }
}

}  // namespace
}  // namespace candela
