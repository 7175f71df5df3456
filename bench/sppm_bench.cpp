// Stochastic progressive photon mapping's cost (integrators/sppm_integrator.h):
//   * BM_SppmCornellBox: the Cornell box at 512x512, max depth 5, a few passes (photons per pass: the pixel count):
//     visible points (samples) per CPU-second, all threads' CPU time; the process's peak RSS and the integrator's
//     own per-pass working set (visible points, per-pixel arrays, grid) plus the film. pbrt-v4's SPPM on this
//     machine class: about 0.135 M samples per CPU-second and 198 MiB (the ratios are ours over those).
//   * BM_<Case>To1Percent<Integrator>: the two caustic probes of tests/integrators/photon_integrator_test.cpp (a spot
//     light seen in a plane mirror, and through a glass slab), measured to a 1 % total error with sppm (it stops on
//     sqrt(se^2 + bias^2 + se_bias^2)) and to a 1 % standard error with photon (its stopping rule counts no bias):
//     wall time, passes, the estimate against the exact value.
//
// Run: build/bench/candela_sppm_bench --benchmark_counters_tabular=true
//
// Measured (2 cores, shared with other work, so noisy): Cornell box, 4 passes, 0.35-0.44 M samples per CPU-second
// (2.6-3.2x pbrt-v4's figure), peak RSS 84 MiB (0.42x), pass working set 59 MiB with the film (88-byte visible
// points). Before the per-sample slots (commit 6f959aa), alternated in one session: 0.267 M against 0.349 M (1.31x),
// 152-byte points, peak 137 MiB, pass 111 MiB. To 1 %: mirror, sppm 113 passes 5.4 s, photon 28 passes 3.7 s;
// slab, sppm 126 passes 13.9 s, photon 4 passes 0.9 s, but 3.8 % low (photon stops on the standard error alone).

#include <benchmark/benchmark.h>

#include "tests/integrators/analytic_caustics.h"

#include <sys/resource.h>

#include <cmath>
#include <memory>

#include "bench/bench_support.h"
#include "integrators/film.h"
#include "integrators/integrator_plan.h"
#include "integrators/sppm_integrator.h"
#include "scenes/scene_loader.h"

namespace candela::bench {
namespace {

constexpr double kPbrtSamplesPerCpuSecond = 0.135e6;
constexpr double kPbrtPeakMiB = 198.0;
constexpr double kMiB = 1024.0 * 1024.0;

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0 / kMiB;  // ru_maxrss: KiB on Linux
}

void BM_SppmCornellBox(benchmark::State& state) {
  const CornellBox& box = cornell_box();
  SppmSettings s;
  s.max_depth = kMaxDepth;
  const SppmIntegrator integrator(*box.scene, s);
  RenderSettingsResolved r = bench_settings(0);
  r.spp = static_cast<int>(state.range(0));
  double cpu = 0.0;
  std::uint64_t samples = 0;
  for (auto _ : state) {
    Film film(kSize, kSize);
    const double c0 = process_cpu_seconds();
    const RenderStats stats = integrator.render(box.camera, r, film, {});
    cpu += process_cpu_seconds() - c0;
    samples += stats.paths;
    benchmark::DoNotOptimize(film.samples(0, 0));
  }
  const SppmPassMemory m = integrator.last_pass_memory();
  // The film: 40 bytes per pixel (XYZ and Y^2 sums, count), no spectral bins, no splats.
  const double film_bytes = static_cast<double>(kSize) * kSize * 40.0;
  const double rate = static_cast<double>(samples) / cpu;
  state.counters["samples_per_cpu_s"] = rate;
  state.counters["ratio_to_pbrt"] = rate / kPbrtSamplesPerCpuSecond;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  state.counters["rss_ratio_to_pbrt"] = peak_rss_mib() / kPbrtPeakMiB;
  state.counters["visible_points"] = static_cast<double>(m.visible_points);
  state.counters["bytes_per_vp"] = static_cast<double>(m.bytes_per_visible_point);
  state.counters["pass_MiB"] = (static_cast<double>(m.total()) + film_bytes) / kMiB;
  state.counters["vp_MiB"] = static_cast<double>(m.visible_point_bytes) / kMiB;
  state.counters["pixel_MiB"] = static_cast<double>(m.per_pixel_bytes) / kMiB;
  state.counters["grid_MiB"] = static_cast<double>(m.grid_bytes) / kMiB;
}
BENCHMARK(BM_SppmCornellBox)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// The analytic caustics of tests/integrators/analytic_caustics.h (scenes/analytic/).
const std::string kMirror = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-in-mirror.json");
const std::string kSlab = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-through-slab.json");

double mirror_exact() { return test::spot_in_mirror_exact(); }
double slab_exact() { return test::spot_through_slab_exact(); }

void to_1_percent(benchmark::State& state, const std::string& json, double exact, IntegratorKind kind) {
  const SceneDescription d = parse_scene(json, "caustic.json");
  const auto scene = Scene::build(d);
  IntegratorSettings settings;
  settings.kind = kind;
  settings.path.max_depth = settings.photon.max_depth = settings.sppm.max_depth = d.render.max_depth;
  const IntegratorPlan plan = plan_integrator(*scene, settings);
  const auto integrator = make_integrator(*scene, settings, plan);
  ProbeRun run;
  double cpu = 0.0;
  for (auto _ : state) {
    ProbeRunSettings s;
    s.rel_error = 0.01;
    s.samples = 16;  // passes at least, as `candela measure` (fewer give too uncertain a standard error to stop on)
    s.max_samples = 1 << 16;
    s.time_limit_s = 300.0;
    const double c0 = process_cpu_seconds();
    run = integrator->measure(d.probes, s);
    cpu += process_cpu_seconds() - c0;
  }
  const auto& r = run.probes[0].points[0];
  const double se = r.photopic.standard_error();
  state.counters["lux"] = r.photopic.mean();
  state.counters["exact"] = exact;
  state.counters["rel_dev"] = (r.photopic.mean() - exact) / exact;
  state.counters["rel_se"] = se / exact;
  if (kind == IntegratorKind::sppm) {
    const double b = r.photopic_bias.bias(), sb = r.photopic_bias.bias_standard_error();
    state.counters["rel_bias_est"] = b / exact;
    state.counters["rel_total"] = std::sqrt(se * se + b * b + sb * sb) / exact;
  }
  state.counters["passes"] = static_cast<double>(r.photopic.count());
  state.counters["converged"] = run.converged ? 1 : 0;
  state.counters["seconds"] = run.total_time_s;
  state.counters["cpu_s"] = cpu / static_cast<double>(state.iterations());
}
void BM_MirrorTo1PercentSppm(benchmark::State& state) { to_1_percent(state, kMirror, mirror_exact(), IntegratorKind::sppm); }
void BM_MirrorTo1PercentPhoton(benchmark::State& state) { to_1_percent(state, kMirror, mirror_exact(), IntegratorKind::photon); }
void BM_SlabTo1PercentSppm(benchmark::State& state) { to_1_percent(state, kSlab, slab_exact(), IntegratorKind::sppm); }
void BM_SlabTo1PercentPhoton(benchmark::State& state) { to_1_percent(state, kSlab, slab_exact(), IntegratorKind::photon); }
BENCHMARK(BM_MirrorTo1PercentSppm)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_MirrorTo1PercentPhoton)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_SlabTo1PercentSppm)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_SlabTo1PercentPhoton)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
