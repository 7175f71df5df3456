// The SPPM visible-point grid (VisiblePointGrid): build time for one pass's
// visible points (a 512x512 image, 262144 points) and photon queries per
// second, for the default cube side 2R (at most 8 cubes a query) and for R
// (up to 27).
//
// The visible points are where a pinhole camera's pixel centres see the inside
// of a unit box open towards the camera (a Cornell box without its contents),
// each with a radius of 1.5 pixel footprints at its distance, so the radii vary
// by about 2x between the near walls and the back wall. The queries are photon
// hits spread uniformly over the five walls, in random order. Before timing, a
// sample of queries is checked against a brute-force scan.
//
// Run: build/bench/candela_visible_point_grid_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "integrators/visible_point_grid.h"

namespace candela::bench {
namespace {

constexpr int kResolution = 512;
constexpr std::size_t kQueries = 1 << 18;
constexpr float kCameraZ = -1.2f;  // the camera at (0.5, 0.5, kCameraZ) looks along +z at the box's open face z = 0

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  float uniform() { return static_cast<float>(engine_() >> 40) * 0x1.0p-24f; }

 private:
  std::mt19937_64 engine_;
};

struct Scene {
  std::vector<glm::vec3> positions;
  std::vector<float> radii;
  std::vector<glm::vec3> photons;
};

// Where the ray from the camera through (u, v) on the open face meets the
// box's inside, and at what distance along the unit direction.
glm::vec3 first_wall(float u, float v, float& distance) {
  const glm::vec3 o(0.5f, 0.5f, kCameraZ);
  const glm::vec3 d = glm::vec3(u, v, 0.0f) - o;
  float t = (1.0f - o.z) / d.z;  // back wall
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] != 0.0f) {
      const float wall = d[axis] > 0.0f ? 1.0f : 0.0f;
      const float tw = (wall - o[axis]) / d[axis];
      if (tw > 0.0f) t = std::min(t, tw);
    }
  }
  distance = t * std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return o + t * d;
}

Scene make_scene() {
  Scene s;
  // A pixel is 1/512 wide on the open face, kCameraZ away; wider by distance ratio beyond.
  const float footprint_per_distance = 1.0f / static_cast<float>(kResolution) / -kCameraZ;
  for (int y = 0; y < kResolution; ++y) {
    for (int x = 0; x < kResolution; ++x) {
      float distance;
      const float u = (static_cast<float>(x) + 0.5f) / kResolution, v = (static_cast<float>(y) + 0.5f) / kResolution;
      s.positions.push_back(first_wall(u, v, distance));
      s.radii.push_back(1.5f * footprint_per_distance * distance);
    }
  }
  Random rng(20240612);
  for (std::size_t q = 0; q < kQueries; ++q) {
    const int wall = std::min(static_cast<int>(rng.uniform() * 5.0f), 4);  // back, left, right, floor, ceiling
    const float a = rng.uniform(), b = rng.uniform();
    switch (wall) {
      case 0: s.photons.push_back({a, b, 1.0f}); break;
      case 1: s.photons.push_back({0.0f, a, b}); break;
      case 2: s.photons.push_back({1.0f, a, b}); break;
      case 3: s.photons.push_back({a, 0.0f, b}); break;
      default: s.photons.push_back({a, 1.0f, b});
    }
  }
  return s;
}

const Scene& scene() {
  static const Scene s = make_scene();
  return s;
}

VisiblePointGridSettings settings_for(const Scene& s, int side_in_radii) {
  const float largest = *std::max_element(s.radii.begin(), s.radii.end());
  return {.cell_size = side_in_radii == 2 ? 0.0f : static_cast<float>(side_in_radii) * largest};
}

// Every 256th query against a brute-force scan; exits on a mismatch.
void check(const Scene& s, const VisiblePointGrid& grid) {
  for (std::size_t q = 0; q < s.photons.size(); q += 256) {
    const glm::vec3& x = s.photons[q];
    std::size_t want = 0, got = 0;
    for (std::size_t j = 0; j < s.positions.size(); ++j)
      want += visible_point_distance2(x, s.positions[j]) <= s.radii[j] * s.radii[j];
    grid.for_each_near(x, [&](std::uint32_t) { ++got; });
    if (want != got) {
      std::fprintf(stderr, "query %zu: %zu points, brute force %zu\n", q, got, want);
      std::exit(1);
    }
  }
}

void BM_Build(benchmark::State& state) {
  const Scene& s = scene();
  const VisiblePointGridSettings settings = settings_for(s, static_cast<int>(state.range(0)));
  VisiblePointGrid grid;  // rebuilt in place, as each SPPM pass would
  for (auto _ : state) {
    grid.build(s.positions, s.radii, settings);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(s.positions.size()));
  state.counters["bytes/point"] = static_cast<double>(grid.bytes()) / static_cast<double>(s.positions.size());
}

// The grid for each cube side, built and checked once.
const VisiblePointGrid& checked_grid(int side_in_radii) {
  static const auto grids = [] {
    std::vector<VisiblePointGrid> g(3);
    for (int side : {1, 2}) {
      g[side].build(scene().positions, scene().radii, settings_for(scene(), side));
      check(scene(), g[side]);
    }
    return g;
  }();
  return grids.at(static_cast<std::size_t>(side_in_radii));
}

void BM_Query(benchmark::State& state) {
  const Scene& s = scene();
  const VisiblePointGrid& grid = checked_grid(static_cast<int>(state.range(0)));
  std::size_t q = 0, found = 0;
  for (auto _ : state) {
    grid.for_each_near(s.photons[q], [&](std::uint32_t j) { found += j; });
    q = q + 1 == s.photons.size() ? 0 : q + 1;
  }
  benchmark::DoNotOptimize(found);
  std::size_t visits = 0;
  for (const glm::vec3& x : s.photons) grid.for_each_near(x, [&](std::uint32_t) { ++visits; });
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["points/query"] = static_cast<double>(visits) / static_cast<double>(s.photons.size());
}

// Argument: the cube side in largest radii (2 is the default, 1 the 27-cube case).
BENCHMARK(BM_Build)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Query)->Arg(2)->Arg(1);

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
