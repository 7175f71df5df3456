#include "integrators/photon_kd_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/common.hpp>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "support/test_random.h"

namespace candela {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

enum class Layout { kUniform, kClustered, kPlane, kDuplicates };

const char* name(Layout l) {
  switch (l) {
    case Layout::kUniform: return "uniform";
    case Layout::kClustered: return "clustered";
    case Layout::kPlane: return "plane";
    default: return "duplicates";
  }
}

float u01(test::TestRandom& rng) { return static_cast<float>(rng.uniform()); }

glm::vec3 random_point(Layout layout, test::TestRandom& rng, const std::vector<glm::vec3>& centres) {
  switch (layout) {
    case Layout::kUniform: return {u01(rng), u01(rng), u01(rng)};
    case Layout::kClustered: {  // tight clumps of very different sizes
      const std::size_t c = static_cast<std::size_t>(rng.uniform() * static_cast<double>(centres.size()));
      const float s = 0.001f * static_cast<float>(c + 1);
      return centres[c] + s * glm::vec3(u01(rng) - 0.5f, u01(rng) - 0.5f, u01(rng) - 0.5f);
    }
    case Layout::kPlane: return {u01(rng), u01(rng), 0.25f};  // no extent along z at all
    default:  // a coarse integer grid: many photons at one point, many at equal distances
      return {std::floor(4.0f * u01(rng)), std::floor(4.0f * u01(rng)), std::floor(2.0f * u01(rng))};
  }
}

std::vector<Photon> make_photons(Layout layout, std::size_t n, std::uint64_t seed) {
  test::TestRandom rng(seed);
  std::vector<glm::vec3> centres(8);
  for (auto& c : centres) c = {u01(rng), u01(rng), u01(rng)};
  std::vector<Photon> photons(n);
  for (std::size_t i = 0; i < n; ++i) {
    photons[i].position = random_point(layout, rng, centres);
    photons[i].power = {static_cast<float>(i), 0.0f, 0.0f, 0.0f};  // identifies the input photon
  }
  return photons;
}

// The ascending squared distances of the min(k, all) nearest photons within
// the radius, by looking at every photon.
std::vector<float> brute_force(const PhotonKdTree& tree, const glm::vec3& p, std::size_t k, float radius) {
  std::vector<float> d2;
  for (std::uint32_t i = 0; i < tree.size(); ++i) {
    const float d = photon_distance2(tree[i].position, p);
    if (d <= radius * radius) d2.push_back(d);
  }
  std::sort(d2.begin(), d2.end());
  d2.resize(std::min(k, d2.size()));
  return d2;
}

void expect_matches_brute_force(const PhotonKdTree& tree, const glm::vec3& p, std::size_t k, float radius,
                                std::vector<PhotonNeighbour>& out, const std::string& what) {
  out.push_back({0, -1.0f});  // stale content must go
  tree.knn(p, k, radius, out);
  ASSERT_TRUE(std::is_heap(out.begin(), out.end(),
                           [](const PhotonNeighbour& a, const PhotonNeighbour& b) { return a.distance2 < b.distance2; }))
      << what;
  std::vector<float> got;
  std::vector<std::uint32_t> indices;
  for (const PhotonNeighbour& nb : out) {
    ASSERT_LT(nb.index, tree.size()) << what;
    EXPECT_EQ(nb.distance2, photon_distance2(tree[nb.index].position, p)) << what;
    got.push_back(nb.distance2);
    indices.push_back(nb.index);
  }
  std::sort(indices.begin(), indices.end());
  EXPECT_EQ(std::adjacent_find(indices.begin(), indices.end()), indices.end()) << what << ": a photon twice";
  std::sort(got.begin(), got.end());
  // Equal multisets of distances: the k-th distance is exact, and with ties
  // any choice among the photons at the k-th distance is right.
  ASSERT_EQ(got, brute_force(tree, p, k, radius)) << what;
}

// Every subtree's photons lie on their side of each ancestor's plane, and the
// tree holds exactly the input photons.
void expect_valid_tree(const PhotonKdTree& tree, std::size_t n) {
  ASSERT_EQ(tree.size(), n);
  EXPECT_EQ(tree.bytes(), n * sizeof(Photon));
  std::vector<float> ids;
  for (std::uint32_t i = 0; i < n; ++i) ids.push_back(tree[i].power[0]);
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(ids[i], static_cast<float>(i));
  for (std::size_t i = 0; i < n; ++i) {
    const bool leaf = 2 * i + 1 >= n;
    ASSERT_EQ(tree[static_cast<std::uint32_t>(i)].split_axis() == 3, leaf) << i;
    // Walk up: at each ancestor, which side is node i on?
    for (std::size_t child = i; child > 0;) {
      const std::size_t parent = (child - 1) / 2;
      const Photon& split = tree[static_cast<std::uint32_t>(parent)];
      const int axis = split.split_axis();
      const float v = tree[static_cast<std::uint32_t>(i)].position[axis];
      if (child == 2 * parent + 1) {
        ASSERT_LE(v, split.position[axis]) << i;
      } else {
        ASSERT_GE(v, split.position[axis]) << i;
      }
      child = parent;
    }
  }
}

TEST(PhotonKdTree, EmptyTreeAndZeroK) {
  const PhotonKdTree empty;
  std::vector<PhotonNeighbour> out{{1, 2.0f}};
  empty.knn({0.0f, 0.0f, 0.0f}, 5, kInf, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(PhotonKdTree(std::vector<Photon>{}).size(), 0u);

  const PhotonKdTree tree(make_photons(Layout::kUniform, 10, 1));
  out = {{1, 2.0f}};
  tree.knn({0.5f, 0.5f, 0.5f}, 0, kInf, out);
  EXPECT_TRUE(out.empty());
}

TEST(PhotonKdTree, PhotonsSurviveTheBuild) {
  std::vector<Photon> in = make_photons(Layout::kUniform, 100, 2);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const float t = static_cast<float>(i);
    in[i].set_directions({std::cos(t), std::sin(t), 0.3f}, {0.0f, std::sin(t), std::cos(t)});
  }
  const PhotonKdTree tree(in);
  for (std::uint32_t i = 0; i < tree.size(); ++i) {
    const Photon& p = tree[i];
    const Photon& original = in[static_cast<std::size_t>(p.power[0])];
    EXPECT_EQ(p.position, original.position);
    EXPECT_EQ(p.power, original.power);
    EXPECT_EQ(p.packed & 0x3fffffffu, original.packed & 0x3fffffffu);  // directions; the axis is the tree's
  }
}

TEST(PhotonKdTree, MatchesBruteForce) {
  const std::size_t sizes[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 13, 1000, 100000};
  std::vector<PhotonNeighbour> out;  // reused across queries, as a caller would
  std::uint64_t seed = 100;
  for (Layout layout : {Layout::kUniform, Layout::kClustered, Layout::kPlane, Layout::kDuplicates}) {
    for (std::size_t n : sizes) {
      const PhotonKdTree tree(make_photons(layout, n, ++seed));
      expect_valid_tree(tree, n);
      // Big trees get fewer queries: the brute force is O(n) each.
      const int queries = n >= 100000 ? 12 : 40;
      test::TestRandom rng(++seed);
      for (int q = 0; q < queries; ++q) {
        // Half the queries at a photon (distance 0 exists), half anywhere near the set.
        glm::vec3 p(u01(rng) * 1.2f - 0.1f, u01(rng) * 1.2f - 0.1f, u01(rng) * 1.2f - 0.1f);
        if (layout == Layout::kDuplicates) p = glm::floor(p * 4.0f) + glm::vec3(0.0f, 0.5f, 0.0f) * static_cast<float>(q % 3);
        if (n > 0 && q % 2 == 0) p = tree[static_cast<std::uint32_t>(rng.uniform() * static_cast<double>(n))].position;
        for (std::size_t k : {std::size_t{1}, std::size_t{7}, std::size_t{50}, n + 3}) {
          for (float radius : {kInf, 0.0f, 0.01f, 0.05f, 0.2f, 1.0f}) {
            const std::string what = std::string(name(layout)) + " n=" + std::to_string(n) + " k=" +
                                     std::to_string(k) + " r=" + std::to_string(radius) + " q=" + std::to_string(q);
            expect_matches_brute_force(tree, p, k, radius, out, what);
            if (HasFatalFailure()) return;
          }
        }
      }
    }
  }
}

TEST(PhotonKdTree, RadiusZeroFindsExactlyTheCoincidentPhotons) {
  std::vector<Photon> in(50);
  for (std::size_t i = 0; i < in.size(); ++i) in[i].position = {i % 2 ? 1.0f : 0.5f, 0.25f, 0.0f};
  const PhotonKdTree tree(in);
  std::vector<PhotonNeighbour> out;
  tree.knn({0.5f, 0.25f, 0.0f}, 100, 0.0f, out);
  EXPECT_EQ(out.size(), 25u);
  tree.knn({0.5f, 0.25f, 0.0f}, 10, 0.0f, out);
  EXPECT_EQ(out.size(), 10u);
  tree.knn({0.5f, 0.25f, 1e-3f}, 100, 0.0f, out);
  EXPECT_TRUE(out.empty());
}

TEST(PhotonKdTree, ConcurrentQueriesAgreeWithSerialOnes) {
  const PhotonKdTree tree(make_photons(Layout::kClustered, 20000, 7));
  std::vector<glm::vec3> points;
  test::TestRandom rng(8);
  for (int i = 0; i < 2000; ++i) points.push_back(tree[static_cast<std::uint32_t>(rng.uniform() * 20000.0)].position);
  const auto run = [&](std::size_t first, std::vector<float>& farthest) {
    std::vector<PhotonNeighbour> out;
    for (std::size_t i = first; i < points.size(); i += 2) {
      tree.knn(points[i], 50, 0.01f, out);
      farthest[i] = out.empty() ? -1.0f : out.front().distance2;
    }
  };
  std::vector<float> serial(points.size()), parallel(points.size());
  run(0, serial);
  run(1, serial);
  std::thread a(run, 0, std::ref(parallel)), b(run, 1, std::ref(parallel));
  a.join();
  b.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace candela
