// Wavelength sampling (issue 11, "stiff spectral cases converge"):
//   * BM_TimeToOnePercent/<case>/<strategy>: a luminance probe on a floor whose reflectance rises from 0.1 at
//     580 nm to 0.8 at 590 nm, lit by one lamp of the case's spectrum 2 m above, measured to a 1 % standard error
//     with the fixed visible lobe and with the scene-adapted distribution (same run, 2 threads);
//   * BM_VarianceRatio/<case>: both strategies to the same 65536 samples: the variance per sample of visible over
//     adaptive (> 1: adaptive is better), for seeds 3, 4 and 5 (ratio_seed*) to show the figure's own spread;
//   * BM_QuadratureVarianceRatio: the same ratio for the floor's integrand rho V S by quadrature over u (no tracing);
//   * BM_Sample<kind>: the cost of one SampledWavelengths draw (hero and 3 companions).
//
// Run: build/bench/candela_wavelength_sampling_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "integrators/probe_runner.h"
#include "scenes/scene_loader.h"
#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/line_spectrum.h"
#include "spectral/tabulated_spectrum.h"
#include "spectral/wavelength_distribution.h"

namespace candela::bench {
namespace {

struct Lamp {
  const char* spectrum_json;
  double candela;
};

struct Case {
  const char* name;
  std::vector<Lamp> lamps;  // all at the same point, 2 m above the probe
};

// A white LED as two lamps at one point: a 450 nm blue line (FWHM 20 nm) and a broad phosphor (560 nm, FWHM 100 nm).
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"sodium", {{R"({"line": 589.3, "fwhm": 0.5})", 1000}}},
      {"laser532", {{R"({"line": 532, "fwhm": 0.1})", 1000}}},
      {"F11", {{R"("F11")", 1000}}},
      {"white_led", {{R"({"line": 450, "fwhm": 20})", 30}, {R"({"line": 560, "fwhm": 100})", 970}}},
      {"D65", {{R"("D65")", 1000}}},
      {"A", {{R"("A")", 1000}}},
  };
  return c;
}

std::string scene_json(const Case& c, const char* wavelengths) {
  std::string lights;
  for (const Lamp& l : c.lamps) {
    char one[256];
    std::snprintf(one, sizeof one, R"(%s{"type": "point", "position": [0, 2, 0], "spectrum": %s, "intensity": %g})",
                  lights.empty() ? "" : ", ", l.spectrum_json, l.candela);
    lights += one;
  }
  return std::string(R"({"render": {"max_depth": 4, "wavelengths": ")") + wavelengths + R"("},
    "materials": {"floor": {"type": "lambert", "reflectance": {"nm": [360, 580, 590, 830], "values": [0.1, 0.1, 0.8, 0.8]}}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"}],
    "lights": [)" + lights + R"(],
    "probes": [{"name": "floor", "type": "luminance", "position": [0, 0.1, 0], "direction": [0, -1, 0], "aperture": 0.5}]})";
}

struct Result {
  double mean, se, seconds;
  std::uint64_t n;
  bool converged;
};

Result run(const Case& c, const char* wavelengths, std::uint64_t samples, std::optional<double> rel_error,
           std::uint64_t seed = 3) {
  const SceneDescription d = parse_scene(scene_json(c, wavelengths), std::string(c.name) + ".json");
  const auto scene = Scene::build(d);
  ProbeRunSettings s;
  s.samples = samples;
  s.rel_error = rel_error;
  s.max_samples = 1ull << 27;
  s.time_limit_s = 60.0;  // the lobe on a 0.1 nm line: reported as not converged past a minute
  s.seed = seed;
  s.threads = 2;
  s.tracer.max_depth = d.render.max_depth;
  const ProbeRun r = run_probes(*scene, d.probes, s);
  const auto& st = r.probes[0].points[0].photopic;
  return {st.mean(), st.standard_error(), r.total_time_s, st.count(), r.converged};
}

void BM_TimeToOnePercent(benchmark::State& state, const Case& c, const char* wavelengths) {
  Result r{};
  for (auto _ : state) r = run(c, wavelengths, 1024, 0.01);
  state.counters["seconds"] = r.seconds;
  state.counters["samples"] = static_cast<double>(r.n);
  state.counters["rel_std_error"] = r.se / r.mean;
  state.counters["converged"] = r.converged ? 1 : 0;
}

void BM_VarianceRatio(benchmark::State& state, const Case& c) {
  double ratio[3] = {0, 0, 0};
  double rel_v = 0, rel_a = 0;
  for (auto _ : state) {
    for (int k = 0; k < 3; ++k) {
      const Result v = run(c, "visible", 65536, std::nullopt, 3 + k), a = run(c, "adaptive", 65536, std::nullopt, 3 + k);
      ratio[k] = (v.se * v.se) / (a.se * a.se);  // same n: the ratio of the variances per sample
      if (k == 0) rel_v = v.se / v.mean, rel_a = a.se / a.mean;
    }
  }
  state.counters["ratio_seed3"] = ratio[0];
  state.counters["ratio_seed4"] = ratio[1];
  state.counters["ratio_seed5"] = ratio[2];
  state.counters["rel_se_visible"] = rel_v;
  state.counters["rel_se_adaptive"] = rel_a;
}

// The same variance ratio without tracing: the relative variance per sample of the hero estimator of
// integral(rho V S) for the floor (what the probe measures, direct light only), by quadrature over u (2^20 points).
double quadrature_variance(const WavelengthDistribution& d, const Spectrum& f) {
  constexpr int n = 1 << 20;
  double s = 0, s2 = 0;
  for (int k = 0; k < n; ++k) {
    const SampledWavelengths w = d.sample((k + 0.5) / n);
    double x = 0;
    for (int i = 0; i < SampledWavelengths::kSize; ++i) x += f(w[i]) / w.pdf(i);
    x /= SampledWavelengths::kSize;
    s += x, s2 += x * x;
  }
  s /= n;
  return (s2 / n - s * s) / (s * s);
}

void BM_QuadratureVarianceRatio(benchmark::State& state) {
  const Spectrum rho = tabulated_spectrum({360, 580, 590, 830}, {0.1, 0.1, 0.8, 0.8});
  const std::vector<std::pair<const char*, Spectrum>> lights = {
      {"sodium", line_spectrum(589.3, 0.5)},  {"laser532", line_spectrum(532, 0.1)},
      {"F11", *cie_illuminant("F11")},        {"white_led", line_spectrum(450, 20) * 0.35 + line_spectrum(560, 100)},
      {"D65", *cie_illuminant("D65")},        {"A", *cie_illuminant("A")}};
  for (auto _ : state) {
    for (const auto& [name, s] : lights) {
      const auto d = WavelengthDistribution::adapted({{s, 1.0, name}});
      const Spectrum f = s * cie_y_bar() * rho;
      const double v = quadrature_variance(WavelengthDistribution::visible(), f), a = quadrature_variance(d, f);
      state.counters[std::string(name) + "_ratio"] = v / a;
      std::printf("%-10s %-8s relative variance per sample: visible %.4g, adaptive %.4g, ratio %.4g\n", name,
                  to_string(d.strategy()).c_str(), v, a, v / a);
    }
  }
}
BENCHMARK(BM_QuadratureVarianceRatio)->Unit(benchmark::kMillisecond)->Iterations(1);

WavelengthDistribution two_line_distribution() {
  return WavelengthDistribution::adapted(
      {{line_spectrum(589.3, 0.5), 1.0, "Na"}, {line_spectrum(532.0, 0.1), 1.0, "laser"}, {*cie_illuminant("F11"), 1.0, "F11"}});
}

void sample_loop(benchmark::State& state, const WavelengthDistribution& d) {
  double u = 0.1234;
  for (auto _ : state) {
    u += 0.6180339887498949;
    if (u >= 1.0) u -= 1.0;
    benchmark::DoNotOptimize(d.sample(u));
  }
  state.counters["bins"] = static_cast<double>(d.bins());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_SampleVisible(benchmark::State& state) { sample_loop(state, WavelengthDistribution::visible()); }
void BM_SampleAdaptive(benchmark::State& state) { sample_loop(state, two_line_distribution()); }

void register_all() {
  for (const Case& c : cases()) {
    for (const char* w : {"visible", "adaptive"})
      benchmark::RegisterBenchmark((std::string("BM_TimeToOnePercent/") + c.name + "/" + w).c_str(),
                                   [&c, w](benchmark::State& s) { BM_TimeToOnePercent(s, c, w); })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1)
          ->UseRealTime();
    benchmark::RegisterBenchmark((std::string("BM_VarianceRatio/") + c.name).c_str(),
                                 [&c](benchmark::State& s) { BM_VarianceRatio(s, c); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
  }
}

BENCHMARK(BM_SampleVisible);
BENCHMARK(BM_SampleAdaptive);

}  // namespace
}  // namespace candela::bench

int main(int argc, char** argv) {
  candela::bench::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
