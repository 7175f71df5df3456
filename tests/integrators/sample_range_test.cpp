// Split runs at the integrator level (integrators/sample_range.h): the parts
// of a run are disjoint shares that cover it, and rendering or measuring the
// shares (first_sample) gives exactly the samples of the whole run.

#include "integrators/sample_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "integrators/film.h"
#include "integrators/probe_runner.h"
#include "integrators/renderer.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

TEST(SampleRange, PartsAreDisjointCoverTheRunAndDifferByAtMostOne) {
  for (std::uint64_t total = 0; total < 40; ++total)
    for (std::uint64_t n = 1; n < 9; ++n) {
      std::uint64_t next = 0, lo = UINT64_MAX, hi = 0;
      for (std::uint64_t k = 0; k < n; ++k) {
        const SampleRange r = part_range(total, k, n);
        ASSERT_EQ(r.begin, next) << total << " " << k << "/" << n;
        ASSERT_EQ(r.begin, k * total / n);
        next = r.end;
        lo = std::min(lo, r.count()), hi = std::max(hi, r.count());
      }
      ASSERT_EQ(next, total);
      ASSERT_LE(hi - lo, 1u);
    }
  // No overflow for a huge run: floor(k S / N) with S = 2^62.
  const std::uint64_t big = 1ull << 62;
  EXPECT_EQ(part_range(big, 2, 3).begin, big / 3 * 2 + (big % 3) * 2 / 3);
  EXPECT_EQ(part_range(big, 2, 3).end, big);
}

const char* kBox = R"({
  "camera": {"position": [0, 1, 3], "look_at": [0, 1, 0], "fov": 50, "resolution": [12, 9]},
  "materials": {"w": {"type": "lambert", "reflectance": 0.7}},
  "shapes": [{"type": "rectangle", "corner": [-2, 0, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "w"},
             {"type": "sphere", "center": [0, 0.6, 0], "radius": 0.5, "material": "w"}],
  "lights": [{"type": "point", "position": [0.5, 2, 1], "spectrum": "D65", "intensity": 50}],
  "probes": [{"name": "floor", "type": "illuminance", "position": [1, 0.001, 1], "normal": [0, 1, 0]}]})";

// Rendering samples [0, 2) and [2, 7) into two films is rendering [0, 7): the counts add, the count-weighted mean
// of Y is the whole run's and the second moments combine by Chan et al.'s formula.
TEST(SampleRange, RenderedPartsAreTheWholeRunsSamples) {
  const SceneDescription d = parse_scene(kBox, "box.json");
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, c.width, c.height);
  RenderSettingsResolved s;
  s.seed = 3;
  s.threads = 2;
  s.spp = 7;
  Film whole(c.width, c.height), a(c.width, c.height), b(c.width, c.height);
  render_image(*scene, camera, s, whole, {});
  s.spp = 2;
  render_image(*scene, camera, s, a, {});
  s.first_sample = 2, s.spp = 7;
  render_image(*scene, camera, s, b, {});
  double lit = 0.0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      ASSERT_EQ(a.samples(x, y), 2u);
      ASSERT_EQ(b.samples(x, y), 5u);
      double vw[3], va[3], vb[3];
      whole.xyz(x, y, vw), a.xyz(x, y, va), b.xyz(x, y, vb);
      const double mean = (2.0 * va[1] + 5.0 * vb[1]) / 7.0;
      ASSERT_NEAR(mean, vw[1], 1e-12 * std::abs(vw[1]) + 1e-300);
      const double m2 = a.y_m2(x, y) + b.y_m2(x, y) + 2.0 * (va[1] - mean) * (va[1] - mean) +
                        5.0 * (vb[1] - mean) * (vb[1] - mean);
      ASSERT_NEAR(m2, whole.y_m2(x, y), 1e-9 * (whole.y_m2(x, y) + vw[1] * vw[1]) + 1e-300);
      lit += vw[1] > 0.0;
    }
  EXPECT_GT(lit, 20);  // 40 of the 108 pixels see the lit floor or sphere: the comparison is not of zeros
}

// A probe run's samples [0, 100) and [100, 300) merged are the 300 samples of one run.
TEST(SampleRange, MeasuredPartsAreTheWholeRunsSamples) {
  const SceneDescription d = parse_scene(kBox, "box.json");
  const auto scene = Scene::build(d);
  ProbeRunSettings s;
  s.seed = 8;
  s.threads = 2;
  s.samples = 300;
  const ProbeRun whole = run_probes(*scene, d.probes, s);
  s.samples = 100;
  const ProbeRun a = run_probes(*scene, d.probes, s);
  s.first_sample = 100, s.samples = 200;
  const ProbeRun b = run_probes(*scene, d.probes, s);
  RunningStatistics merged = a.probes[0].points[0].photopic;
  merged.merge(b.probes[0].points[0].photopic);
  const RunningStatistics& w = whole.probes[0].points[0].photopic;
  EXPECT_EQ(merged.count(), 300u);
  EXPECT_GT(w.mean(), 0.0);
  EXPECT_NEAR(merged.mean(), w.mean(), 1e-13 * w.mean());
  EXPECT_NEAR(merged.standard_error(), w.standard_error(), 1e-10 * w.standard_error());
  // And the shares are not the same samples twice: part b alone differs from part a.
  EXPECT_NE(a.probes[0].points[0].photopic.mean(), b.probes[0].points[0].photopic.mean());
}

}  // namespace
}  // namespace candela
