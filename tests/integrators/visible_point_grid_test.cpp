#include "integrators/visible_point_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "support/test_random.h"

namespace candela {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

enum class Layout { kUniform, kClustered, kPlane };
enum class Radii { kRange, kEqual, kFewHugeManyTiny, kSomeZero };

const char* name(Layout l) {
  switch (l) {
    case Layout::kUniform: return "uniform";
    case Layout::kClustered: return "clustered";
    default: return "plane";
  }
}

const char* name(Radii r) {
  switch (r) {
    case Radii::kRange: return "range";
    case Radii::kEqual: return "equal";
    case Radii::kFewHugeManyTiny: return "huge+tiny";
    default: return "some-zero";
  }
}

float u01(test::TestRandom& rng) { return static_cast<float>(rng.uniform()); }

struct PointSet {
  std::vector<glm::vec3> positions;
  std::vector<float> radii;
};

PointSet make_points(Layout layout, Radii radii, std::size_t n, std::uint64_t seed) {
  test::TestRandom rng(seed);
  std::vector<glm::vec3> centres(8);
  for (auto& c : centres) c = {u01(rng), u01(rng), u01(rng)};
  PointSet set;
  for (std::size_t i = 0; i < n; ++i) {
    glm::vec3 p;
    switch (layout) {
      case Layout::kUniform: p = {u01(rng), u01(rng), u01(rng)}; break;
      case Layout::kClustered: {  // tight clumps of very different sizes
        const std::size_t c = static_cast<std::size_t>(rng.uniform() * static_cast<double>(centres.size()));
        const float s = 0.002f * static_cast<float>(c + 1);
        p = centres[c] + s * glm::vec3(u01(rng) - 0.5f, u01(rng) - 0.5f, u01(rng) - 0.5f);
        break;
      }
      default: p = {u01(rng), u01(rng), 0.25f};  // a cube boundary's neighbourhood is all there is along z
    }
    float r;
    switch (radii) {
      case Radii::kRange: r = 0.001f + 0.04f * u01(rng); break;
      case Radii::kEqual: r = 0.02f; break;
      case Radii::kFewHugeManyTiny: r = u01(rng) < 0.005f ? 0.3f + 0.3f * u01(rng) : 1e-4f + 1e-3f * u01(rng); break;
      default: r = u01(rng) < 0.3f ? 0.0f : 0.005f + 0.02f * u01(rng);
    }
    set.positions.push_back(p);
    set.radii.push_back(r);
  }
  return set;
}

// The points j with distance2 <= r_j^2, by looking at every point, ascending.
std::vector<std::uint32_t> brute_force(const PointSet& set, const glm::vec3& x) {
  std::vector<std::uint32_t> found;
  for (std::uint32_t j = 0; j < set.positions.size(); ++j) {
    const glm::vec3& p = set.positions[j];
    const float r = set.radii[j];
    if (r > 0.0f && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
        visible_point_distance2(x, p) <= r * r) {
      found.push_back(j);
    }
  }
  return found;
}

// Visited indices in visiting order.
std::vector<std::uint32_t> visited(const VisiblePointGrid& grid, const glm::vec3& x) {
  std::vector<std::uint32_t> out;
  grid.for_each_near(x, [&](std::uint32_t j) { out.push_back(j); });
  return out;
}

void expect_matches_brute_force(const VisiblePointGrid& grid, const PointSet& set, const glm::vec3& x,
                                const std::string& what) {
  std::vector<std::uint32_t> got = visited(grid, x);
  std::sort(got.begin(), got.end());
  ASSERT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << what << ": a point visited twice";
  ASSERT_EQ(got, brute_force(set, x)) << what << " at (" << x.x << ", " << x.y << ", " << x.z << ")";
}

// Queries near and at the points (where the answers are) and anywhere around.
std::vector<glm::vec3> queries(const PointSet& set, int count, std::uint64_t seed) {
  test::TestRandom rng(seed);
  std::vector<glm::vec3> out;
  const std::size_t n = set.positions.size();
  for (int q = 0; q < count; ++q) {
    glm::vec3 x(u01(rng) * 1.2f - 0.1f, u01(rng) * 1.2f - 0.1f, u01(rng) * 1.2f - 0.1f);
    if (n > 0 && q % 3 != 0) {
      const std::size_t j = static_cast<std::size_t>(rng.uniform() * static_cast<double>(n));
      const float r = set.radii[j];
      x = set.positions[j];
      // Just inside or just beyond its radius along one axis, or exactly at it.
      if (q % 3 == 1) x[q % 2 == 0 ? 0 : 2] += r * (0.9f + 0.2f * u01(rng));
    }
    out.push_back(x);
  }
  return out;
}

TEST(VisiblePointGrid, EmptyGridVisitsNothing) {
  VisiblePointGrid grid;
  EXPECT_TRUE(visited(grid, {0.0f, 0.0f, 0.0f}).empty());  // never built
  grid.build({}, {});
  EXPECT_TRUE(grid.empty());
  EXPECT_TRUE(visited(grid, {0.0f, 0.0f, 0.0f}).empty());
  // Only points that are left out.
  const std::vector<glm::vec3> p{{0.0f, 0.0f, 0.0f}, {kNaN, 0.0f, 0.0f}, {0.0f, kInf, 0.0f}};
  const std::vector<float> r{0.0f, 1.0f, 1.0f};
  grid.build(p, r);
  EXPECT_EQ(grid.size(), 0u);
  EXPECT_TRUE(visited(grid, {0.0f, 0.0f, 0.0f}).empty());
}

TEST(VisiblePointGrid, RejectsBadInput) {
  VisiblePointGrid grid;
  const std::vector<glm::vec3> p{{0.0f, 0.0f, 0.0f}};
  EXPECT_THROW(grid.build(p, std::vector<float>{}), std::invalid_argument);
  EXPECT_THROW(grid.build(p, std::vector<float>{-1.0f}), std::invalid_argument);
  EXPECT_THROW(grid.build(p, std::vector<float>{kNaN}), std::invalid_argument);
  EXPECT_THROW(grid.build(p, std::vector<float>{kInf}), std::invalid_argument);
  EXPECT_THROW(grid.build(p, std::vector<float>{1.0f}, {.cell_size = -1.0f}), std::invalid_argument);
  EXPECT_THROW(grid.build(p, std::vector<float>{1.0f}, {.cell_size = kInf}), std::invalid_argument);
}

TEST(VisiblePointGrid, LeavesOutZeroRadiiAndNonFinitePositions) {
  PointSet set;
  set.positions = {
      {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {kNaN, 0.5f, 0.5f}, {0.5f, -kInf, 0.5f}, {0.51f, 0.5f, 0.5f}};
  set.radii = {0.1f, 0.0f, 0.1f, 0.1f, 0.1f};
  VisiblePointGrid grid;
  grid.build(set.positions, set.radii);
  EXPECT_EQ(grid.size(), 2u);
  EXPECT_EQ(visited(grid, {0.5f, 0.5f, 0.5f}).size(), 2u);
  expect_matches_brute_force(grid, set, {0.5f, 0.5f, 0.5f}, "coincident");
  expect_matches_brute_force(grid, set, {0.605f, 0.5f, 0.5f}, "one in reach");
  EXPECT_TRUE(visited(grid, {kNaN, 0.5f, 0.5f}).empty());
  EXPECT_TRUE(visited(grid, {kInf, 0.5f, 0.5f}).empty());
}

TEST(VisiblePointGrid, MatchesBruteForce) {
  VisiblePointGrid grid;  // rebuilt for every set, as a renderer would each pass
  std::uint64_t seed = 1000;
  for (Layout layout : {Layout::kUniform, Layout::kClustered, Layout::kPlane}) {
    for (Radii radii : {Radii::kRange, Radii::kEqual, Radii::kFewHugeManyTiny, Radii::kSomeZero}) {
      for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}, std::size_t{100000}}) {
        const PointSet set = make_points(layout, radii, n, ++seed);
        grid.build(set.positions, set.radii);
        // Big sets get fewer queries: the brute force is O(n) each.
        const int count = n >= 100000 ? 60 : 600;
        const std::string what = std::string(name(layout)) + " " + name(radii) + " n=" + std::to_string(n);
        for (const glm::vec3& x : queries(set, count, ++seed)) {
          expect_matches_brute_force(grid, set, x, what);
          if (HasFatalFailure()) return;
        }
      }
    }
  }
}

TEST(VisiblePointGrid, PointsOnCubeBoundaries) {
  // Points and queries on a lattice of the cube side, where floor() decides
  // between neighbours: equal radii 0.25 give cubes of side just above 0.5.
  PointSet set;
  for (int i = -4; i <= 4; ++i) {
    for (int j = -4; j <= 4; ++j) {
      for (int k = -4; k <= 4; ++k) {
        set.positions.push_back(glm::vec3(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k)) * 0.25f);
        set.radii.push_back(0.25f);
      }
    }
  }
  VisiblePointGrid grid;
  grid.build(set.positions, set.radii);
  for (const glm::vec3& p : set.positions) {
    for (const glm::vec3& d : {glm::vec3(0.0f), glm::vec3(0.125f, 0.0f, 0.0f), glm::vec3(0.25f, 0.25f, 0.0f),
                               glm::vec3(0.0f, 0.0f, -0.25f)}) {
      expect_matches_brute_force(grid, set, p + d, "lattice");
      if (HasFatalFailure()) return;
    }
  }
}

TEST(VisiblePointGrid, TinyTablesShareSlotsWithoutVisitingTwice) {
  const PointSet set = make_points(Layout::kUniform, Radii::kRange, 5000, 77);
  VisiblePointGrid grid;
  for (std::size_t table : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{16}}) {
    grid.build(set.positions, set.radii, {.table_size = table});
    EXPECT_EQ(grid.table_size(), std::bit_ceil(table));
    for (const glm::vec3& x : queries(set, 300, 78)) {
      expect_matches_brute_force(grid, set, x, "table " + std::to_string(table));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(VisiblePointGrid, GivenCellSizes) {
  // From below R (raised to R: up to 27 cubes a query) to much bigger than 2R.
  const PointSet set = make_points(Layout::kClustered, Radii::kRange, 5000, 91);
  const float largest = *std::max_element(set.radii.begin(), set.radii.end());
  VisiblePointGrid grid;
  for (float cell : {0.1f * largest, largest, 1.5f * largest, 2.0f * largest, 10.0f * largest}) {
    grid.build(set.positions, set.radii, {.cell_size = cell});
    EXPECT_GE(grid.cell_size(), static_cast<double>(std::max(cell, largest)));
    for (const glm::vec3& x : queries(set, 300, 92)) {
      expect_matches_brute_force(grid, set, x, "cell " + std::to_string(cell));
      if (HasFatalFailure()) return;
    }
  }
}

TEST(VisiblePointGrid, FarFromTheOriginAndTinyRadii) {
  // Coordinates that are many cubes from the origin, and radii whose squares are subnormal.
  test::TestRandom rng(5);
  PointSet set;
  for (int i = 0; i < 2000; ++i) {
    set.positions.push_back(glm::vec3(1e6f) + glm::vec3(u01(rng), u01(rng), u01(rng)) * 0.01f);
    set.radii.push_back(i % 2 ? 1e-3f : 1e-20f);
  }
  VisiblePointGrid grid;
  grid.build(set.positions, set.radii);
  for (const glm::vec3& x : queries(set, 500, 6)) {
    expect_matches_brute_force(grid, set, x, "far");
    if (HasFatalFailure()) return;
  }
}

// Memory of a grid built once from the first n points of a set.
std::size_t fresh_bytes(const PointSet& set, std::size_t n) {
  VisiblePointGrid grid;
  grid.build(std::span(set.positions).first(n), std::span(set.radii).first(n));
  return grid.bytes();
}

TEST(VisiblePointGrid, RebuildingWithFewerPointsKeepsOnlyWhatItNeeds) {
  const PointSet set = make_points(Layout::kUniform, Radii::kRange, 100000, 11);
  VisiblePointGrid grid;
  grid.build(set.positions, set.radii);
  const std::size_t big = grid.bytes();
  EXPECT_EQ(big, fresh_bytes(set, 100000));
  EXPECT_LE(big, 100000 * 20 + (131072 + 1) * 4 + 64);

  // A little smaller: the storage is reused, not reallocated.
  grid.build(std::span(set.positions).first(90000), std::span(set.radii).first(90000));
  EXPECT_EQ(grid.bytes(), big);
  // Far smaller: the storage is released down to what a fresh grid holds.
  grid.build(std::span(set.positions).first(1000), std::span(set.radii).first(1000));
  EXPECT_EQ(grid.bytes(), fresh_bytes(set, 1000));
  grid.build({}, {});
  EXPECT_LE(grid.bytes(), 2 * sizeof(std::uint32_t));
  for (const glm::vec3& x : queries(set, 20, 12)) EXPECT_TRUE(visited(grid, x).empty());
}

TEST(VisiblePointGrid, RepeatedBuildsStayWithinTheLargestBuild) {
  const PointSet set = make_points(Layout::kClustered, Radii::kSomeZero, 50000, 21);
  test::TestRandom rng(22);
  VisiblePointGrid grid;
  std::size_t largest = 0;
  for (int pass = 0; pass < 100; ++pass) {
    const std::size_t n = 1000 + static_cast<std::size_t>(rng.uniform() * 49000.0);
    largest = std::max(largest, fresh_bytes(set, n));
    grid.build(std::span(set.positions).first(n), std::span(set.radii).first(n));
    ASSERT_LE(grid.bytes(), largest) << "pass " << pass;
  }
  // And the last build still answers right.
  grid.build(std::span(set.positions).first(20000), std::span(set.radii).first(20000));
  const PointSet prefix{{set.positions.begin(), set.positions.begin() + 20000},
                        {set.radii.begin(), set.radii.begin() + 20000}};
  for (const glm::vec3& x : queries(prefix, 200, 23)) expect_matches_brute_force(grid, prefix, x, "after 100 builds");
}

TEST(VisiblePointGrid, ConcurrentQueriesAgreeWithSerialOnes) {
  const PointSet set = make_points(Layout::kClustered, Radii::kRange, 20000, 31);
  VisiblePointGrid grid;
  grid.build(set.positions, set.radii);
  const std::vector<glm::vec3> xs = queries(set, 4000, 32);
  const auto run = [&](std::size_t first, std::vector<std::size_t>& counts) {
    for (std::size_t i = first; i < xs.size(); i += 2) {
      std::size_t sum = 0;
      grid.for_each_near(xs[i], [&](std::uint32_t j) { sum += j + 1; });
      counts[i] = sum;
    }
  };
  std::vector<std::size_t> serial(xs.size()), parallel(xs.size());
  run(0, serial);
  run(1, serial);
  std::thread a(run, 0, std::ref(parallel)), b(run, 1, std::ref(parallel));
  a.join();
  b.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace candela
