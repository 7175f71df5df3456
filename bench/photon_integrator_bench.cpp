// The photon integrator's cost (issue 9):
//   * photons traced per CPU-second (all threads' CPU time): the Cornell box's global map, and the caustic map
//     of a spot light over a mirror floor;
//   * the mirror-case probe (a spot light seen in a plane mirror, 51.54 lx exactly) to a 1 % standard error with
//     --integrator photon, against the path tracer, which never gets there (it cannot sample the light: 0 +- 0).
//
// Run: build/bench/candela_photon_integrator_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include "tests/integrators/analytic_caustics.h"

#include <cstdio>

#include "bench/bench_support.h"
#include "integrators/integrator_plan.h"
#include "integrators/photon_integrator.h"
#include "integrators/photon_tracer.h"
#include "scenes/scene_loader.h"

namespace candela::bench {
namespace {

const std::string kMirror = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-in-mirror.json");

struct Loaded {
  SceneDescription d;
  std::unique_ptr<Scene> scene;
};

const Loaded& mirror() {
  static const Loaded l = [] {
    Loaded m;
    m.d = parse_scene(kMirror, "mirror.json");
    m.scene = Scene::build(m.d);
    return m;
  }();
  return l;
}

void trace(benchmark::State& state, const Scene& scene, PhotonMapKind kind) {
  const std::uint64_t count = static_cast<std::uint64_t>(state.range(0));
  const SampledWavelengths lambda = SampledWavelengths::sample_visible(0.5);
  double cpu = 0.0;
  std::uint64_t traced = 0, stored = 0, pass = 0;
  for (auto _ : state) {
    PhotonTraceStats stats;
    const double c0 = process_cpu_seconds();
    auto photons = trace_photons(scene, kind, count, kMaxDepth, lambda, kSeed, pass++, stats);
    cpu += process_cpu_seconds() - c0;
    benchmark::DoNotOptimize(photons.data());
    traced += stats.emitted, stored += stats.stored;
  }
  state.counters["photons_per_cpu_s"] = static_cast<double>(traced) / cpu;
  state.counters["stored_per_emitted"] = static_cast<double>(stored) / static_cast<double>(traced);
}

void BM_TraceGlobalPhotonsCornellBox(benchmark::State& state) {
  trace(state, *cornell_box().scene, PhotonMapKind::global);
}
BENCHMARK(BM_TraceGlobalPhotonsCornellBox)->Arg(200'000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraceCausticPhotonsMirror(benchmark::State& state) { trace(state, *mirror().scene, PhotonMapKind::caustic); }
BENCHMARK(BM_TraceCausticPhotonsMirror)->Arg(200'000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Time to a 1 % standard error on the mirror probe, and how far the value is from the exact one.
void mirror_probe(benchmark::State& state, IntegratorKind kind) {
  const Loaded& m = mirror();
  IntegratorSettings settings;
  settings.kind = kind;
  settings.path.max_depth = settings.photon.max_depth = 8;
  const IntegratorPlan plan = plan_integrator(*m.scene, settings);
  const auto integrator = make_integrator(*m.scene, settings, plan);
  const double exact = test::spot_in_mirror_exact();
  ProbeRun run;
  for (auto _ : state) {
    ProbeRunSettings s;
    s.rel_error = 0.01;
    s.samples = kind == IntegratorKind::photon ? 16 : 1024;
    s.max_samples = kind == IntegratorKind::photon ? 4096 : (1u << 20);
    run = integrator->measure(m.d.probes, s);
  }
  const auto& st = run.probes[0].points[0].photopic;
  state.counters["lux"] = st.mean();
  state.counters["std_error"] = st.standard_error();
  state.counters["exact"] = exact;
  state.counters["samples_or_passes"] = static_cast<double>(st.count());
  state.counters["converged"] = run.converged ? 1 : 0;
}
void BM_MirrorProbeTo1PercentPhoton(benchmark::State& state) { mirror_probe(state, IntegratorKind::photon); }
void BM_MirrorProbeTo1PercentPath(benchmark::State& state) { mirror_probe(state, IntegratorKind::path); }
BENCHMARK(BM_MirrorProbeTo1PercentPhoton)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_MirrorProbeTo1PercentPath)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// One pass of the Cornell box at 128x128 (global map, final gathering), with and without shadow photons: what the
// shadow rays they save are worth in time on a scene whose shadow rays are cheap.
void cornell_pass(benchmark::State& state, bool shadow_photons) {
  const CornellBox& box = cornell_box();
  PhotonMapSettings s;
  s.max_depth = kMaxDepth;
  s.shadow_photons = shadow_photons;
  const PhotonIntegrator integrator(*box.scene, s, false, true);
  const auto& c = *box.description.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 128, 128);
  RenderSettingsResolved r;
  r.spp = 1;
  RenderStats stats;
  for (auto _ : state) {
    Film film(128, 128);
    stats = integrator.render(camera, r, film, {});
  }
  state.counters["shadow_rays"] = static_cast<double>(stats.rays.shadow);
  state.counters["shadow_rays_skipped"] = static_cast<double>(stats.rays.shadow_skipped);
}
void BM_CornellPhotonPass(benchmark::State& state) { cornell_pass(state, false); }
void BM_CornellPhotonPassShadowPhotons(benchmark::State& state) { cornell_pass(state, true); }
BENCHMARK(BM_CornellPhotonPass)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_CornellPhotonPassShadowPhotons)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
