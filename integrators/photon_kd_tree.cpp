#include "integrators/photon_kd_tree.h"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <stdexcept>

namespace candela {
namespace {

constexpr int kLeafAxis = 3;  // the axis bits of a node without children

// Nodes in the root's left subtree of a left-balanced tree of n nodes: the
// full levels' share plus as much of the last level as fits on the left.
std::size_t left_subtree_size(std::size_t n) {
  if (n <= 1) return 0;
  const int depth = static_cast<int>(std::bit_width(n)) - 1;  // levels 0..depth
  const std::size_t half = std::size_t{1} << (depth - 1);     // last-level slots on the left
  const std::size_t last = n - ((std::size_t{1} << depth) - 1);
  return (half - 1) + std::min(last, half);
}

int largest_extent_axis(const Photon* begin, const Photon* end) {
  float lo_x = begin->position.x, lo_y = begin->position.y, lo_z = begin->position.z;
  float hi_x = lo_x, hi_y = lo_y, hi_z = lo_z;
  for (const Photon* e = begin + 1; e != end; ++e) {
    lo_x = std::min(lo_x, e->position.x), hi_x = std::max(hi_x, e->position.x);
    lo_y = std::min(lo_y, e->position.y), hi_y = std::max(hi_y, e->position.y);
    lo_z = std::min(lo_z, e->position.z), hi_z = std::max(hi_z, e->position.z);
  }
  const float x = hi_x - lo_x, y = hi_y - lo_y, z = hi_z - lo_z;
  return x >= y ? (x >= z ? 0 : 2) : (y >= z ? 1 : 2);
}

// nth_element along one axis, with the axis fixed per instantiation rather
// than looked up in every comparison.
template <int kAxis>
void partition_on(Photon* first, Photon* nth, Photon* last) {
  std::nth_element(first, nth, last,
                   [](const Photon& a, const Photon& b) { return a.position[kAxis] < b.position[kAxis]; });
}

void partition_at(Photon* first, Photon* nth, Photon* last, int axis) {
  if (axis == 0) {
    partition_on<0>(first, nth, last);
  } else if (axis == 1) {
    partition_on<1>(first, nth, last);
  } else {
    partition_on<2>(first, nth, last);
  }
}

// Restores the max-heap on distance2 after heap[0] was replaced.
void sift_down(PhotonNeighbour* heap, std::size_t size) {
  const PhotonNeighbour moving = heap[0];
  std::size_t i = 0;
  for (;;) {
    std::size_t child = 2 * i + 1;
    if (child >= size) break;
    if (child + 1 < size && heap[child + 1].distance2 > heap[child].distance2) ++child;
    if (heap[child].distance2 <= moving.distance2) break;
    heap[i] = heap[child];
    i = child;
  }
  heap[i] = moving;
}

bool nearer(const PhotonNeighbour& a, const PhotonNeighbour& b) { return a.distance2 < b.distance2; }

}  // namespace

PhotonKdTree::PhotonKdTree(std::vector<Photon> photons) {
  const std::size_t n = photons.size();
  if (n > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("PhotonKdTree: more than 2^32 - 1 photons");
  if (n == 0) return;

  // Partition the photons in place, subtree by subtree: each subtree's median
  // stays where nth_element put it, and source[node] records where that is.
  std::vector<std::uint32_t> source(n);
  struct Subtree {
    std::size_t node, begin, end;  // heap node, and its photons' range
  };
  std::vector<Subtree> pending;
  pending.reserve(64);
  pending.push_back({0, 0, n});
  while (!pending.empty()) {
    const Subtree s = pending.back();
    pending.pop_back();
    Photon* const first = photons.data() + s.begin;
    Photon* const last = photons.data() + s.end;
    if (s.end - s.begin == 1) {
      first->set_split_axis(kLeafAxis);
      source[s.node] = static_cast<std::uint32_t>(s.begin);
      continue;
    }
    const int axis = largest_extent_axis(first, last);
    const std::size_t median = s.begin + left_subtree_size(s.end - s.begin);
    partition_at(first, photons.data() + median, last, axis);
    photons[median].set_split_axis(axis);
    source[s.node] = static_cast<std::uint32_t>(median);
    if (median > s.begin) pending.push_back({2 * s.node + 1, s.begin, median});
    if (median + 1 < s.end) pending.push_back({2 * s.node + 2, median + 1, s.end});
  }

  // Then into heap order, photons[node] = photons[source[node]], in place by
  // following each cycle of the permutation (source[i] = i marks done).
  for (std::size_t start = 0; start < n; ++start) {
    if (source[start] == start) continue;
    const Photon held = photons[start];
    std::size_t i = start;
    for (;;) {
      const std::size_t from = source[i];
      source[i] = static_cast<std::uint32_t>(i);
      if (from == start) {
        photons[i] = held;
        break;
      }
      photons[i] = photons[from];
      i = from;
    }
  }
  photons_ = std::move(photons);
}

void PhotonKdTree::knn(const glm::vec3& p, std::size_t k, float max_radius, std::vector<PhotonNeighbour>& out) const {
  out.clear();
  const std::size_t n = photons_.size();
  if (k == 0 || n == 0) return;
  // Squared search radius: max_radius^2 until k photons are held, then the
  // farthest held one's distance2 (a photon must then be strictly nearer).
  float bound = max_radius * max_radius;
  const auto consider = [&](std::size_t node) {
    const float d2 = photon_distance2(photons_[node].position, p);
    if (out.size() < k) {
      if (d2 > bound) return;
      out.push_back({static_cast<std::uint32_t>(node), d2});
      std::push_heap(out.begin(), out.end(), nearer);
      if (out.size() == k) bound = out.front().distance2;
    } else if (d2 < bound) {
      out.front() = {static_cast<std::uint32_t>(node), d2};
      sift_down(out.data(), k);
      bound = out.front().distance2;
    }
  };

  // Far subtrees put off on the way down, with their squared distance to the
  // splitting plane. The way down holds at most one per level, and a tree of
  // fewer than 2^32 nodes has at most 32 levels.
  struct Deferred {
    std::uint32_t node;
    float plane2;
  };
  std::array<Deferred, 32> deferred;
  int top = 0;
  std::size_t node = 0;
  for (;;) {
    for (;;) {
      consider(node);
      const std::size_t left = 2 * node + 1;
      if (left >= n) break;  // a leaf
      const Photon& split = photons_[node];
      const int axis = split.split_axis();
      const float d = p[axis] - split.position[axis];
      const std::size_t near = d < 0.0f ? left : left + 1, far = d < 0.0f ? left + 1 : left;
      if (far < n && d * d <= bound) deferred[top++] = {static_cast<std::uint32_t>(far), d * d};
      if (near >= n) break;  // the one node with a left child only, queried from its right
      node = near;
    }
    do {
      if (top == 0) return;
      --top;
    } while (deferred[top].plane2 > bound);
    node = deferred[top].node;
  }
}

}  // namespace candela
