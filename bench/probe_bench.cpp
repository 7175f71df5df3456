// Probe estimation cost (issue 5's targets):
//   * point-source direct query: time per probe evaluation (target <= 3 us, exact);
//   * Lambertian disk: time to a 1 % standard error (target <= 0.1 ms per probe);
//   * integrating sphere, rho = 0.9: time to a 0.1 % standard error on 2 threads (target <= 0.5 s).
//
// Run: build/bench/candela_probe_bench

#include <benchmark/benchmark.h>

#include "integrators/probe_estimator.h"
#include "integrators/probe_runner.h"
#include "scenes/scene_loader.h"

namespace candela::bench {
namespace {

struct Loaded {
  SceneDescription d;
  std::unique_ptr<Scene> scene;
};

Loaded load(const char* json) {
  Loaded l;
  l.d = parse_scene(json, "bench.json");
  l.scene = Scene::build(l.d);
  return l;
}

const char* kPointSource = R"({
  "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "A", "intensity": 1000}],
  "probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]})";
const char* kDisk = R"({
  "shapes": [{"type": "disk", "center": [0, 1.5, 0], "normal": [0, -1, 0], "radius": 0.5,
              "emission": {"spectrum": "D65", "luminance": 1000}}],
  "probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]})";
const char* kSphere = R"({
  "render": {"max_depth": 1000000},
  "materials": {"wall": {"type": "lambert", "reflectance": 0.9}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}],
  "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65", "flux": 1000}],
  "probes": [{"name": "p", "type": "illuminance", "position": [0, -1, 0], "normal": [0, 1, 0]}]})";

void BM_PointSourceEvaluation(benchmark::State& state) {
  const Loaded l = load(kPointSource);
  const ProbeEstimator e(*l.scene, {});
  std::uint64_t i = 0;
  for (auto _ : state) {
    SampleStream s(1, 0, i++);
    benchmark::DoNotOptimize(e.illuminance({0, 0, 0}, {0, 1, 0}, s));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// Time to reach a relative standard error, reported with the samples it took.
void time_to_error(benchmark::State& state, const char* json, double rel_error, int threads) {
  const Loaded l = load(json);
  ProbeRunSettings s;
  s.samples = 64;
  s.rel_error = rel_error;
  s.threads = threads;
  s.tracer.max_depth = l.d.render.max_depth;
  if (l.d.render.roulette_threshold) s.tracer.roulette_threshold = static_cast<float>(*l.d.render.roulette_threshold);
  double samples = 0, err = 0;
  for (auto _ : state) {
    const ProbeRun run = run_probes(*l.scene, l.d.probes, s);
    const auto& st = run.probes[0].points[0].photopic;
    samples = static_cast<double>(st.count());
    err = st.standard_error() / st.mean();
  }
  state.counters["samples"] = samples;
  state.counters["rel_std_error"] = err;
}

void BM_DiskToOnePercent(benchmark::State& state) { time_to_error(state, kDisk, 0.01, 1); }
void BM_IntegratingSphereToPointOnePercent(benchmark::State& state) { time_to_error(state, kSphere, 0.001, 2); }

BENCHMARK(BM_PointSourceEvaluation);
BENCHMARK(BM_DiskToOnePercent)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IntegratingSphereToPointOnePercent)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
