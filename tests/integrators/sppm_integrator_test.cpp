// Progressive photon mapping (integrators/sppm_integrator.h): the coverage of
// its 95 % interval on analytic caustics, the rate at which its error falls
// with the passes, agreement with the path tracer on the Cornell box, memory
// that does not grow with the passes, and determinism across thread counts.

#include <gtest/gtest.h>

#include "integrators/analytic_caustics.h"
#include "integrators/cornell_image_support.h"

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

using test::Cornell;
using test::Region;
using test::cornell_regions;
using test::load_cornell;
using test::region_mean;
using test::region_standard_error;
using test::render_settings;
using test::y_of;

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

// The two analytic caustics (tests/integrators/analytic_caustics.h).
const std::string kMirror = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-in-mirror.json");
const std::string kSlab = test::analytic_scene(CANDELA_SOURCE_DIR, "spot-through-slab.json");
double mirror_exact() { return test::spot_in_mirror_exact(); }
double slab_exact() { return test::spot_through_slab_exact(); }
// 1. Coverage of the stated 95 % interval over 20 seeds: at least 17 of 20 contain the exact value (a correct
//    interval misses 3 or more with probability 7.5 %, 4 or more 1.6 %, 5 or more 0.26 %; failing at 4 keeps the
//    false-alarm rate at 1.6 % for fixed seeds that either pass or fail).
void check_coverage(const std::string& json, double exact, const char* what, SppmSettings sppm, std::uint64_t passes) {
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


// 2. Consistency: the error against the exact value falls as N^-1/3 (alpha = 2/3). A spot light (1000 cd, 60
//    degree cone) 0.3 m above a mirror floor, aimed down; a black plate 0.6 m up, facing down, sees its image at
//    h = 0.9 m: E0 = I / h^2 on the axis. Photons gathered within radius r average E over the disk:
//    E_r = (2 I h / r^2) (1 / h - 1 / sqrt(h^2 + r^2)), exactly (no second-order model needed), so with r_1 = 0.3 m
//    pass 1 reads 7.6 % low: bias and noise are of the same size and the test has power against a radius that
//    does not shrink (bias constant: the error would level off) or shrinks too fast (noise ~ N^-alpha/2 with a larger
//    alpha... the fitted slope moves). Over 4, 16, 64, 256 passes the exact radius sequence gives local slopes
//    between -0.352 (noise alone: sqrt(sum 1/t_i) / N) and the disk bias's own (computed below, -0.267; both
//    are -1/3 only asymptotically). The tolerance: with S seeds and errors e = b + noise (noise sd s), the mean of
//    e^2 has variance (4 b^2 s^2 + 2 s^4) / S, so ln RMS has standard error
//    sqrt(4 b^2 s^2 + 2 s^4) / (2 (b^2 + s^2) sqrt(S)): 1 / sqrt(2 S) for pure noise, less when the bias dominates
//    (b and s estimated per N from the seeds' mean and spread); the least-squares slope over x = ln N then has
//    standard error sqrt(sum w_i^2 sigma_i^2), w_i = (x_i - mean x) / sum (x - mean x)^2; allowed: the model range
//    widened by 3 of those. Measured (16 seeds): RMS 7.1, 3.6, 3.4, 2.2 %, almost all bias.
const char* kNearMirror = R"({
    "render": {"max_depth": 8},
    "materials": {"mirror": {"type": "mirror", "reflectance": 1}, "black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "mirror"},
               {"type": "rectangle", "corner": [-1, 0.6, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2], "material": "black"}],
    "lights": [{"type": "spot", "position": [0, 0.3, 0], "direction": [0, -1, 0], "cone_angle": 60,
                "spectrum": "A", "intensity": 1000}],
    "probes": [{"name": "plate", "type": "illuminance", "position": [0, 0.6, 0], "normal": [0, -1, 0]}]
  })";

TEST(SppmProbe, ErrorFallsAsNToTheMinusOneThird) {
  constexpr double kI = 1000.0, kH = 0.9, kR1 = 0.3, kAlpha = 2.0 / 3.0;
  const double exact = kI / (kH * kH);
  const auto disk = [&](double r) { return 2.0 * kI * kH / (r * r) * (1.0 / kH - 1.0 / std::sqrt(kH * kH + r * r)); };
  const std::vector<std::uint64_t> ns = {4, 16, 64, 256};
  constexpr int kSeeds = 16;
  SppmSettings s;
  s.photons = 2'000;
  s.probe_samples = 1;
  s.initial_radius_m = static_cast<float>(kR1);
  s.alpha = kAlpha;
  std::vector<double> x, y, log_sigma, bias_model, noise_model;
  double seconds = 0.0;
  for (std::size_t k = 0; k < ns.size(); ++k) {
    const std::uint64_t n = ns[k];
    double bias = 0.0, inv_t = 0.0;
    for (std::uint64_t p = 0; p < n; ++p) {
      const double t = progressive_radius2_scale(p, kAlpha);
      bias += (disk(kR1 * std::sqrt(t)) - exact) / static_cast<double>(n), inv_t += 1.0 / t;
    }
    bias_model.push_back(std::abs(bias));
    noise_model.push_back(std::sqrt(inv_t) / static_cast<double>(n));
    double sq = 0.0, mean_error = 0.0;
    RunningStatistics errors;
    for (int seed = 0; seed < kSeeds; ++seed) {
      const SppmProbeRun m = measure_sppm(kNearMirror, s, n, 1000 * (k + 1) + static_cast<std::uint64_t>(seed));
      seconds += m.seconds;
      const double e = m.run.probes[0].points[0].photopic.mean() - exact;
      sq += e * e, mean_error += e / kSeeds;
      errors.add(e);
    }
    const double rms = std::sqrt(sq / kSeeds);
    const double b2 = mean_error * mean_error, s2 = errors.variance();
    log_sigma.push_back(std::sqrt(4.0 * b2 * s2 + 2.0 * s2 * s2) / (2.0 * (b2 + s2) * std::sqrt(double{kSeeds})));
    std::printf("N %4llu  rms error %8.3f lx (%.2f %%, ln se %.3f)  mean error %+8.3f  spread %7.3f  disk bias (exact) "
                "%+8.3f\n",
                static_cast<unsigned long long>(n), rms, 100.0 * rms / exact, log_sigma.back(), mean_error,
                std::sqrt(s2), bias);
    x.push_back(std::log(static_cast<double>(n)));
    y.push_back(std::log(rms));
  }
  const double count = static_cast<double>(x.size());
  const auto slope_of = [&](const std::vector<double>& v) {
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / count, my += std::log(v[i]) / count;
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (std::log(v[i]) - my), sxx += (x[i] - mx) * (x[i] - mx);
    return sxy / sxx;
  };
  std::vector<double> rms(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) rms[i] = std::exp(y[i]);
  const double slope = slope_of(rms), bias_slope = slope_of(bias_model), noise_slope = slope_of(noise_model);
  double mx = 0.0, sxx = 0.0;
  for (double v : x) mx += v / count;
  for (double v : x) sxx += (v - mx) * (v - mx);
  double var = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) var += std::pow((x[i] - mx) / sxx * log_sigma[i], 2);
  const double se = std::sqrt(var);
  const double lo = std::min(bias_slope, noise_slope) - 3.0 * se, hi = std::max(bias_slope, noise_slope) + 3.0 * se;
  std::printf("fitted slope %.3f (asymptotic -1/3; model over these N: bias %.3f, noise %.3f; slope se %.3f from %d "
              "seeds): allowed [%.3f, %.3f]  (%.1f s)\n",
              slope, bias_slope, noise_slope, se, kSeeds, lo, hi, seconds);
  EXPECT_GT(slope, lo);
  EXPECT_LT(slope, hi);
  EXPECT_LT(slope, -0.1) << "the error does not fall with the passes";
  EXPECT_LT(hi, -0.1) << "the test has too little power (more seeds)";
}


// ---------------------------------------------------------------------------------------------------------------
// Images: the Cornell box.

// 5. Determinism across thread counts: everything random is a function of the seed, and the photons' contributions
//    are added to the visible points in photon-block order whatever thread traced them, so 1 and 2 threads give the
//    same bits (before that fix, with atomic float additions, about 640 of 1024 pixels differed by up to one ulp).
TEST(SppmDeterminism, ImageWhateverTheThreadCount) {
  constexpr int kSize = 32;
  const Cornell c = load_cornell(kSize);
  SppmSettings s;
  s.max_depth = c.description.render.max_depth;
  const SppmIntegrator sppm(*c.scene, s);
  Film a(kSize, kSize), b(kSize, kSize), d(kSize, kSize);
  sppm.render(c.camera, render_settings(3, 7, 1), a, {});
  sppm.render(c.camera, render_settings(3, 7, 2), b, {});
  sppm.render(c.camera, render_settings(3, 8, 2), d, {});
  int same = 0, differ = 0, other_seed = 0;
  double worst = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double ya = y_of(a, x, y), yb = y_of(b, x, y);
      same += ya == yb;
      differ += ya != yb;
      if (ya != yb) worst = std::max(worst, std::abs(ya - yb) / std::max(std::abs(ya), 1e-30));
      other_seed += ya != y_of(d, x, y);
    }
  std::printf("1 against 2 threads: %d of %d pixels identical, worst relative difference %.3g; another seed changes "
              "%d\n", same, kSize * kSize, worst, other_seed);
  EXPECT_EQ(differ, 0) << "worst relative difference " << worst;
  EXPECT_GT(other_seed, kSize * kSize / 2);
}

TEST(SppmDeterminism, ProbesWhateverTheThreadCount) {
  SppmSettings s;
  s.photons = 20'000;
  s.probe_samples = 4;
  const SppmProbeRun a = measure_sppm(kSlab, s, 4, 3, 1), b = measure_sppm(kSlab, s, 4, 3, 2),
                     d = measure_sppm(kSlab, s, 4, 4, 2);
  const auto& pa = a.run.probes[0].points[0];
  const auto& pb = b.run.probes[0].points[0];
  std::printf("slab, 1 thread %.9g +- %.6g (bias %.6g), 2 threads %.9g +- %.6g (bias %.6g), relative difference %.3g\n",
              pa.photopic.mean(), pa.photopic.standard_error(), pa.photopic_bias.bias(), pb.photopic.mean(),
              pb.photopic.standard_error(), pb.photopic_bias.bias(),
              std::abs(pa.photopic.mean() - pb.photopic.mean()) / pa.photopic.mean());
  EXPECT_EQ(pa.photopic.mean(), pb.photopic.mean());
  EXPECT_EQ(pa.scotopic.mean(), pb.scotopic.mean());
  EXPECT_EQ(pa.photopic.standard_error(), pb.photopic.standard_error());
  EXPECT_EQ(pa.photopic_bias.bias(), pb.photopic_bias.bias());
  EXPECT_NE(pa.photopic.mean(), d.run.probes[0].points[0].photopic.mean());
}


// 4. Memory does not grow with the passes: each pass's visible points and photons are dropped before the next. The
//    128x128 Cornell box with N and 10 N passes, each in a child process (this binary re-run on the hidden test
//    below, so that earlier tests' allocations do not mask the render's), whose peak resident set wait4 reports.
//    Allowed: 10 % (measured: see the printed figures).
TEST(SppmMemory, DISABLED_ChildRendersTheCornellBox) {
  const char* passes = std::getenv("CANDELA_SPPM_MEMORY_PASSES");
  ASSERT_NE(passes, nullptr);
  constexpr int kSize = 128;
  const Cornell c = load_cornell(kSize);
  SppmSettings s;
  s.max_depth = c.description.render.max_depth;
  const SppmIntegrator sppm(*c.scene, s);
  Film f(kSize, kSize);
  const RenderStats stats = sppm.render(c.camera, render_settings(std::atoi(passes), 3), f, {});
  EXPECT_EQ(stats.passes_completed, std::atoi(passes));
}

struct ChildPeak {
  long max_rss_kb = -1;
  int status = -1;
};

ChildPeak render_in_child(int passes) {
  const std::string env = "CANDELA_SPPM_MEMORY_PASSES=" + std::to_string(passes);
  const pid_t pid = fork();
  if (pid == 0) {
    // Only async-signal-safe calls before exec (the parent may run TBB threads).
    char filter[] = "--gtest_filter=SppmMemory.DISABLED_ChildRendersTheCornellBox";
    char disabled[] = "--gtest_also_run_disabled_tests";
    char self[] = "/proc/self/exe";
    char* argv[] = {self, filter, disabled, nullptr};
    putenv(const_cast<char*>(env.c_str()));
    execv(self, argv);
    _exit(127);
  }
  ChildPeak peak;
  if (pid < 0) return peak;
  struct rusage usage {};
  if (wait4(pid, &peak.status, 0, &usage) == pid) peak.max_rss_kb = usage.ru_maxrss;
  return peak;
}

TEST(SppmMemory, TenTimesThePassesSamePeakMemory) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // AddressSanitizer keeps freed blocks in its quarantine (and both keep shadow memory), so a process's peak RSS
  // grows with every pass's freed buffers whatever the program does; the figure says nothing about Candela's own
  // memory. The Release suite (scripts/test) asserts this test.
  GTEST_SKIP() << "peak RSS under a sanitizer measures its quarantine and shadow memory; asserted in the Release suite";
#endif
  constexpr int kPasses = 3;
  const ChildPeak few = render_in_child(kPasses), many = render_in_child(10 * kPasses);
  ASSERT_TRUE(WIFEXITED(few.status) && WEXITSTATUS(few.status) == 0) << few.status;
  ASSERT_TRUE(WIFEXITED(many.status) && WEXITSTATUS(many.status) == 0) << many.status;
  std::printf("128x128 Cornell box: peak RSS %ld kB after %d passes, %ld kB after %d passes (%+.2f %%)\n",
              few.max_rss_kb, kPasses, many.max_rss_kb, 10 * kPasses,
              100.0 * static_cast<double>(many.max_rss_kb - few.max_rss_kb) / static_cast<double>(few.max_rss_kb));
  ASSERT_GT(few.max_rss_kb, 0);
  EXPECT_LT(static_cast<double>(many.max_rss_kb), 1.10 * static_cast<double>(few.max_rss_kb));
}


// 3. SPPM against the path tracer on the 32x32 Cornell box, region by region (as tests/integrators/photon_render_test.cpp
//    does for the photon integrator). The pixels of one pass share its photons, so per-pixel errors understate a
//    region's: each pass k is rendered alone into its own film (one pass, its own seed) with the radius pass k of a
//    progressive run has (initial_radius_pixels 2 sqrt(t_k)), and a region's standard error is the spread of the
//    per-pass means. Tolerance: 4 combined standard errors plus a one-sided bias allowance, measured:
//  * SPPM lower. The visible point's disk (2 pixel footprints at pass 1, ~16 cm at 32x32) reaches past the walls'
//    edges, where no photons arrive, and spans the falloff of the light: measured with 1024 passes against 8192 spp
//    (CANDELA_SPPM_CORNELL_PASSES / _SPP), 21 of 24 regions lower: blocks -0.4 .. -3.9 % (block 3,3 -3.5 %,
//    -10 sigma; block 2,3 -3.87 +- 0.91 %), short block -3.85 +- 0.66 %, tall block -2.8 %, floor -1.8 %, back wall
//    -0.9 %, whole image -0.87 %. Largest plus 2.5 of its standard errors: 6.1 % at 1024 passes (mean t 0.163). The
//    edge deficit scales with r (mean sqrt t: x1.56 at 64 passes), a curvature bias with r^2 (mean t: x2.42);
//    taking the larger, 6.1 % x 2.42 = 14.8 %: kLowAllowance 15 %. (At 64 passes measured: worst -12.2 +- 3.6 %,
//    block 2,3.)
//  * SPPM higher: measured at most +0.56 +- 0.86 % (red wall): 0.56 + 2.5 x 0.86 = 2.7 %, kHighAllowance 3 %.
//    Missing indirect light (a third of most regions, more in the shadows) or photons off by 2 fails.
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

TEST(SppmRender, CornellBoxRegionsAgreeWithThePathTracer) {
  constexpr int kSize = 32;
  const Cornell c = load_cornell(kSize);
  const auto all = cornell_regions(c, kSize);
  for (const auto& r : all) ASSERT_GT(r.pixels.size(), 40u) << r.name;
  // CANDELA_SPPM_CORNELL_PASSES / _SPP: the long run that measured the allowance.
  const int passes = env_int("CANDELA_SPPM_CORNELL_PASSES", 64), spp = env_int("CANDELA_SPPM_CORNELL_SPP", 512);
  IntegratorSettings path_settings;
  path_settings.kind = IntegratorKind::path;
  path_settings.path.max_depth = c.description.render.max_depth;
  const auto path = make_integrator(*c.scene, path_settings, plan_integrator(*c.scene, path_settings));
  Film path_film(kSize, kSize);
  path->render(c.camera, render_settings(spp, 11), path_film, {});
  std::vector<RunningStatistics> over_passes(all.size());
  for (int pass = 0; pass < passes; ++pass) {
    SppmSettings s;
    s.max_depth = c.description.render.max_depth;
    s.initial_radius_pixels =
        2.0f * static_cast<float>(std::sqrt(progressive_radius2_scale(static_cast<std::uint64_t>(pass), s.alpha)));
    const SppmIntegrator sppm(*c.scene, s);
    Film f(kSize, kSize);
    sppm.render(c.camera, render_settings(1, 100 + static_cast<std::uint64_t>(pass)), f, {});
    for (std::size_t i = 0; i < all.size(); ++i) over_passes[i].add(region_mean(f, all[i]));
  }
  constexpr double kLowAllowance = 0.15, kHighAllowance = 0.03;
  test::expect_regions_agree(path_film, over_passes, all, kLowAllowance, kHighAllowance, "sppm");
}


// 3b. SPPM's spectral layer integrates to its own Y, within the 1 nm binning bound of photon_render_test.cpp's
//     SpectralLayerIntegratesToY: per pixel |K_m sum_b S_b integral_b y-bar - Y| <= K_m sum_b S_b step (max_b y-bar
//     - min_b y-bar), the bound below 5 % of Y.
TEST(SppmRender, SpectralLayerIntegratesToY) {
  constexpr int kSize = 32;
  const Cornell c = load_cornell(kSize);
  SppmSettings s;
  s.max_depth = c.description.render.max_depth;
  const SppmIntegrator sppm(*c.scene, s);
  const SpectralBinning bins(360.0, 830.0, 1.0);
  Film f(kSize, kSize, bins);
  sppm.render(c.camera, render_settings(3, 21), f, {});
  test::expect_spectral_layer_integrates_to_y(f, bins, "sppm");
}

}  // namespace
}  // namespace candela
