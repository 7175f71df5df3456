// The photon map's kd-tree (PhotonKdTree) against nanoflann's
// KDTreeSingleIndexAdaptor over the same photons: build time, k-nearest
// queries per second within a maximum radius, and memory per photon.
//
// Photons lie on the six faces of the unit box, 30% spread evenly and 70% in
// 24 Gaussian clumps of different widths (caustic-like); queries are at
// photon positions, in random order. nanoflann uses leaf size 10 (its default)
// and a result set with the same bounded max-heap and radius as ours, so the
// two differ only in the tree. nanoflann reads points through its index array
// wherever they lie, so it runs twice: over the photons in input (random)
// order, and over a copy stored in its own leaf order (the fair comparison
// for a photon map, which may store its photons in any order). Before timing,
// every query point is checked to give the same number of photons and the
// same farthest distance from all three.
//
// Run: build/bench/candela_photon_map_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "integrators/photon_kd_tree.h"

namespace candela::bench {
namespace {

constexpr std::size_t kNanoflannLeafSize = 10;
constexpr float kMaxRadius = 0.025f;  // k-limited in the clumps, radius-limited between them for k = 200
constexpr std::size_t kQueries = 1 << 14;

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  float uniform() { return static_cast<float>(engine_() >> 40) * 0x1.0p-24f; }
  float gaussian() {  // Box-Muller; one of the pair is enough here
    const float u = 1.0f - uniform(), v = uniform();
    return std::sqrt(-2.0f * std::log(u)) * std::cos(6.2831853f * v);
  }

 private:
  std::mt19937_64 engine_;
};

// A point on face f of the unit box at face coordinates (a, b) in [0, 1]^2.
glm::vec3 on_face(int f, float a, float b) {
  glm::vec3 p(0.0f);
  const int axis = f / 2;
  p[axis] = static_cast<float>(f % 2);
  p[(axis + 1) % 3] = a;
  p[(axis + 2) % 3] = b;
  return p;
}

std::vector<Photon> box_photons(std::size_t n) {
  Random rng(20240611);
  struct Clump {
    int face;
    float a, b, sigma;
  };
  std::vector<Clump> clumps(24);
  for (auto& c : clumps) c = {std::min(static_cast<int>(rng.uniform() * 6.0f), 5), rng.uniform(), rng.uniform(), 0.005f + 0.05f * rng.uniform()};
  std::vector<Photon> photons(n);
  for (std::size_t i = 0; i < n; ++i) {
    int face;
    glm::vec3 p;
    if (rng.uniform() < 0.3f) {
      face = std::min(static_cast<int>(rng.uniform() * 6.0f), 5);
      p = on_face(face, rng.uniform(), rng.uniform());
    } else {
      const Clump& c = clumps[static_cast<std::size_t>(rng.uniform() * static_cast<float>(clumps.size()))];
      face = c.face;
      p = on_face(face, std::clamp(c.a + c.sigma * rng.gaussian(), 0.0f, 1.0f),
                  std::clamp(c.b + c.sigma * rng.gaussian(), 0.0f, 1.0f));
    }
    glm::vec3 normal(0.0f);  // into the box
    normal[face / 2] = face % 2 ? -1.0f : 1.0f;
    const glm::vec3 from = normal + glm::vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f);
    photons[i] = make_photon(p, from, normal, SampledSpectrum(1e-6f));
  }
  return photons;
}

// nanoflann's view of a photon array.
struct PhotonCloud {
  const std::vector<Photon>* photons;
  std::size_t kdtree_get_point_count() const { return photons->size(); }
  float kdtree_get_pt(std::uint32_t i, std::size_t axis) const { return (*photons)[i].position[static_cast<int>(axis)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using NanoflannTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PhotonCloud>, PhotonCloud, 3, std::uint32_t>;

// The k nearest within a radius for nanoflann, kept the way PhotonKdTree
// keeps them (a max-heap, the bound shrinking to the k-th distance once full).
class BoundedHeapResult {
 public:
  BoundedHeapResult(std::size_t k, float max_radius, std::vector<PhotonNeighbour>& out)
      : k_(k), out_(out), bound_(std::nextafter(max_radius * max_radius, INFINITY)) {  // nanoflann keeps d < bound
    out_.clear();
  }
  std::size_t size() const { return out_.size(); }
  bool full() const { return out_.size() == k_; }
  float worstDist() const { return bound_; }
  bool addPoint(float d2, std::uint32_t index) {
    const auto nearer = [](const PhotonNeighbour& a, const PhotonNeighbour& b) { return a.distance2 < b.distance2; };
    if (out_.size() < k_) {
      out_.push_back({index, d2});
      std::push_heap(out_.begin(), out_.end(), nearer);
      if (out_.size() == k_) bound_ = out_.front().distance2;
    } else if (d2 < bound_) {  // nanoflann compares with the bound as it was when it entered the leaf
      std::pop_heap(out_.begin(), out_.end(), nearer);
      out_.back() = {index, d2};
      std::push_heap(out_.begin(), out_.end(), nearer);
      bound_ = out_.front().distance2;
    }
    return true;
  }

 private:
  std::size_t k_;
  std::vector<PhotonNeighbour>& out_;
  float bound_;
};

// One photon set, the trees over it, and the query points; built once per size.
struct Fixture {
  explicit Fixture(std::size_t n) : photons(box_photons(n)), ours(photons), cloud{&photons} {
    const nanoflann::KDTreeSingleIndexAdaptorParams params(kNanoflannLeafSize);
    nanoflann_tree = std::make_unique<NanoflannTree>(3, cloud, params);
    // nanoflann reads the points where they are; give it a second chance with
    // them stored in its own leaf order, as ours are stored in tree order.
    for (std::uint32_t i : nanoflann_tree->vAcc) leaf_ordered.push_back(photons[i]);
    leaf_ordered_cloud.photons = &leaf_ordered;
    leaf_ordered_tree = std::make_unique<NanoflannTree>(3, leaf_ordered_cloud, params);
    Random rng(7);
    for (std::size_t q = 0; q < kQueries; ++q)
      queries.push_back(photons[static_cast<std::size_t>(rng.uniform() * static_cast<float>(n))].position);
    for (std::size_t k : {50, 200}) check(k);
  }
  std::vector<Photon> photons;  // nanoflann's point cloud (input order)
  PhotonKdTree ours;
  PhotonCloud cloud;
  std::unique_ptr<NanoflannTree> nanoflann_tree;
  std::vector<Photon> leaf_ordered;  // the same photons in nanoflann_tree's order
  PhotonCloud leaf_ordered_cloud;
  std::unique_ptr<NanoflannTree> leaf_ordered_tree;
  std::vector<glm::vec3> queries;
  std::map<std::size_t, double> photons_per_query;  // by k

  static void nanoflann_knn(const NanoflannTree& tree, const glm::vec3& p, std::size_t k,
                            std::vector<PhotonNeighbour>& out) {
    BoundedHeapResult result(k, kMaxRadius, out);
    const float q[3] = {p.x, p.y, p.z};
    tree.findNeighbors(result, q, nanoflann::SearchParams());
  }

  // All three find the same photons (by count and farthest distance) at every query point.
  void check(std::size_t k) {
    std::vector<PhotonNeighbour> a, b, c;
    std::size_t found = 0;
    for (std::size_t q = 0; q < kQueries; ++q) {
      ours.knn(queries[q], k, kMaxRadius, a);
      nanoflann_knn(*nanoflann_tree, queries[q], k, b);
      nanoflann_knn(*leaf_ordered_tree, queries[q], k, c);
      const float fa = a.empty() ? 0.0f : a.front().distance2, fb = b.empty() ? 0.0f : b.front().distance2,
                  fc = c.empty() ? 0.0f : c.front().distance2;
      if (a.size() != b.size() || a.size() != c.size() || fa != fb || fa != fc) {
        std::fprintf(stderr, "photon_map_bench: the trees disagree at query %zu (%zu, %zu, %zu photons)\n", q,
                     a.size(), b.size(), c.size());
        std::abort();
      }
      found += a.size();
    }
    photons_per_query[k] = static_cast<double>(found) / static_cast<double>(kQueries);
  }
};

const Fixture& fixture(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Fixture>> cache;  // benchmark-only; runs are single-threaded
  auto& f = cache[n];
  if (!f) f = std::make_unique<Fixture>(n);
  return *f;
}

void BM_BuildOurs(benchmark::State& state) {
  const auto photons = box_photons(static_cast<std::size_t>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<Photon> copy = photons;
    state.ResumeTiming();
    PhotonKdTree tree(std::move(copy));
    bytes = tree.bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes/photon"] = static_cast<double>(bytes) / static_cast<double>(photons.size());
}

void BM_BuildNanoflann(benchmark::State& state) {
  const auto photons = box_photons(static_cast<std::size_t>(state.range(0)));
  const PhotonCloud cloud{&photons};
  std::size_t bytes = 0;
  for (auto _ : state) {
    NanoflannTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kNanoflannLeafSize));
    bytes = tree.usedMemory(tree);
    benchmark::DoNotOptimize(bytes);
  }
  // Its index, and the photons it reads through the adaptor.
  state.counters["index_bytes/photon"] = static_cast<double>(bytes) / static_cast<double>(photons.size());
  state.counters["bytes/photon"] = static_cast<double>(bytes + photons.size() * sizeof(Photon)) /
                                   static_cast<double>(photons.size());
}

enum class Tree { kOurs, kNanoflann, kNanoflannLeafOrder };

template <Tree kTree>
void BM_Knn(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  const auto k = static_cast<std::size_t>(state.range(1));
  std::vector<PhotonNeighbour> out;
  out.reserve(k);
  std::size_t q = 0;
  for (auto _ : state) {
    if constexpr (kTree == Tree::kOurs) {
      f.ours.knn(f.queries[q], k, kMaxRadius, out);
    } else {
      Fixture::nanoflann_knn(kTree == Tree::kNanoflann ? *f.nanoflann_tree : *f.leaf_ordered_tree, f.queries[q], k, out);
    }
    benchmark::DoNotOptimize(out.data());
    q = (q + 1) % kQueries;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["photons/query"] = f.photons_per_query.at(k);  // mean over all query points
}

void BM_KnnOurs(benchmark::State& state) { BM_Knn<Tree::kOurs>(state); }
void BM_KnnNanoflann(benchmark::State& state) { BM_Knn<Tree::kNanoflann>(state); }
void BM_KnnNanoflannLeafOrder(benchmark::State& state) { BM_Knn<Tree::kNanoflannLeafOrder>(state); }

BENCHMARK(BM_BuildOurs)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildNanoflann)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KnnOurs)->ArgsProduct({{100000, 1000000}, {50, 200}});
BENCHMARK(BM_KnnNanoflann)->ArgsProduct({{100000, 1000000}, {50, 200}});
BENCHMARK(BM_KnnNanoflannLeafOrder)->ArgsProduct({{100000, 1000000}, {50, 200}});

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
