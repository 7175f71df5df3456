// Path-tracing throughput on the built-in Cornell box (scenes/cornell-box.json)
// at 512x512, max depth 5, kSpectrumSamples wavelengths per sample, next to
// the raw Embree rate for exactly the rays the tracer casts.
//
//   PathTracing/threads:T          render_image, 1 sample per pixel per iteration:
//                                  samples/s, rays/s (camera + bounce + shadow),
//                                  samples per CPU-second (samples/s / T) and per
//                                  process CPU-second (measured).
//   EmbreeReplay/threads:T/...     the rays of one such render (recorded once
//                                  through a RayObserver) replayed through
//                                  rtcIntersect1 / rtcOccluded1, set up as
//                                  GeometryScene does: robust (the renderer's
//                                  setting) or not, at each build quality.
//   ShadingOverhead/threads:T      per iteration, the render and then the replay
//                                  of its rays, timed back to back, so the ratio
//                                  is measured within one run on a noisy machine:
//                                  embree_share = replay time / render time.
//
// Run: build/bench/candela_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <cstdint>

#include "bench/bench_support.h"
#include "integrators/film.h"
#include "integrators/sample_stream.h"
#include "spectral/dense_spectrum.h"
#include "spectral/tabulated_spectrum.h"

namespace candela::bench {
namespace {

// Recorded once, on first use.
const Recording& recording() {
  static const Recording r = record_rays();
  return r;
}

// ---- Benchmarks -----------------------------------------------------------

void set_render_counters(benchmark::State& state, int threads, std::uint64_t samples, const RayCounts& rays,
                         double cpu_seconds) {
  using benchmark::Counter;
  const double n = static_cast<double>(samples);
  state.counters["samples_per_s"] = Counter(n, Counter::kIsRate);
  state.counters["samples_per_cpu_s"] = Counter(n / threads, Counter::kIsRate);
  state.counters["samples_per_process_cpu_s"] = Counter(cpu_seconds > 0 ? n / cpu_seconds : 0.0);
  state.counters["rays_per_s"] = Counter(static_cast<double>(rays.total()), Counter::kIsRate);
  state.counters["rays_per_sample"] = Counter(static_cast<double>(rays.total()) / n);
  state.counters["shadow_rays_per_sample"] = Counter(static_cast<double>(rays.shadow) / n);
}

void PathTracing(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const CornellBox& box = cornell_box();
  Film film(kSize, kSize);  // reused: samples keep accumulating, as in a longer render
  std::uint64_t samples = 0;
  RayCounts rays;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    const RenderStats stats = render_image(*box.scene, box.camera, bench_settings(threads), film, {});
    samples += static_cast<std::uint64_t>(kSize) * kSize * kSpp;
    rays += stats.rays;
  }
  set_render_counters(state, threads, samples, rays, process_cpu_seconds() - cpu0);
}

void EmbreeReplay(benchmark::State& state, bool robust, RTCBuildQuality quality) {
  const int threads = static_cast<int>(state.range(0));
  const Recording& rec = recording();
  const auto scene = cornell_box_with(robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE, quality);
  std::uint64_t rays = 0, hits = 0;
  for (auto _ : state) {
    hits += replay(scene->geometry().embree_scene(), rec.rays, threads);
    rays += rec.rays.size();
  }
  using benchmark::Counter;
  state.counters["rays_per_s"] = Counter(static_cast<double>(rays), Counter::kIsRate);
  state.counters["rays_per_cpu_s"] = Counter(static_cast<double>(rays) / threads, Counter::kIsRate);
  state.counters["hit_fraction"] = Counter(rays ? static_cast<double>(hits) / static_cast<double>(rays) : 0.0);
}

void ShadingOverhead(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const CornellBox& box = cornell_box();
  const Recording& rec = recording();
  Film film(kSize, kSize);
  double render_s = 0.0, replay_s = 0.0;
  std::uint64_t samples = 0;
  RayCounts rays;
  for (auto _ : state) {
    const double t0 = wall_seconds();
    const RenderStats stats = render_image(*box.scene, box.camera, bench_settings(threads), film, {});
    const double t1 = wall_seconds();
    benchmark::DoNotOptimize(replay(box.scene->geometry().embree_scene(), rec.rays, threads));
    const double t2 = wall_seconds();
    if (stats.rays.total() != rec.rays.size()) {
      state.SkipWithError("the render cast other rays than the recorded ones");
      break;
    }
    render_s += t1 - t0, replay_s += t2 - t1;
    samples += static_cast<std::uint64_t>(kSize) * kSize * kSpp;
    rays += stats.rays;
  }
  using benchmark::Counter;
  const double n = static_cast<double>(rays.total());
  const double per_cpu_s = render_s > 0 ? static_cast<double>(samples) / render_s / threads : 0.0;
  state.counters["tracer_samples_per_cpu_s"] = Counter(per_cpu_s);
  state.counters["tracer_rays_per_s"] = Counter(render_s > 0 ? n / render_s : 0.0);
  state.counters["embree_rays_per_s"] = Counter(replay_s > 0 ? n / replay_s : 0.0);
  // Fraction of the render's time its rays take in Embree alone (>= 0.5 is the target).
  state.counters["embree_share"] = Counter(render_s > 0 ? replay_s / render_s : 0.0);
}

// Sampling a spectrum at a path's wavelengths, exactly (virtual eval, binary
// search) and baked: the Cornell box's emission (400-700 nm, zero outside)
// and a reflectance tabulated every 4 nm.
Spectrum bench_spectrum(bool emission) {
  std::vector<double> v;
  for (int i = 0; i <= 75; ++i) v.push_back(0.2 + 0.5 * (i % 7) / 7.0);
  if (emission) return tabulated_spectrum({400, 500, 600, 700}, {0.0, 8.0, 15.6, 18.4}) * 0.02;
  return regular_tabulated_spectrum(400, 4, v, Extrapolation::clamp);
}

std::vector<SampledWavelengths> bench_wavelengths() {
  std::vector<SampledWavelengths> w;
  for (std::uint64_t i = 0; i < 4096; ++i)
    w.push_back(SampledWavelengths::sample_visible(SampleStream(kSeed, i, 0).wavelength_u()));
  return w;
}

void SpectrumSample(benchmark::State& state, bool emission, bool baked) {
  const Spectrum exact = bench_spectrum(emission);
  const DenseSpectrum dense(exact);
  const auto lambdas = bench_wavelengths();
  std::size_t k = 0;
  for (auto _ : state) {
    const SampledWavelengths& l = lambdas[k++ & 4095];
    benchmark::DoNotOptimize(baked ? dense.sample(l) : exact.sample(l));
  }
  state.counters["lookups_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * SampledSpectrum::kSize,
                                                       benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(SpectrumSample, reflectance_exact, false, false);
BENCHMARK_CAPTURE(SpectrumSample, reflectance_baked, false, true);
BENCHMARK_CAPTURE(SpectrumSample, emission_exact, true, false);
BENCHMARK_CAPTURE(SpectrumSample, emission_baked, true, true);

BENCHMARK(PathTracing)->ArgName("threads")->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(EmbreeReplay, robust_high, true, RTC_BUILD_QUALITY_HIGH)
    ->ArgName("threads")->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(EmbreeReplay, robust_medium, true, RTC_BUILD_QUALITY_MEDIUM)
    ->ArgName("threads")->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(EmbreeReplay, fast_high, false, RTC_BUILD_QUALITY_HIGH)
    ->ArgName("threads")->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(EmbreeReplay, fast_medium, false, RTC_BUILD_QUALITY_MEDIUM)
    ->ArgName("threads")->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(ShadingOverhead)->ArgName("threads")->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(5.0);

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
