#pragma once
// PhotonKdTree: the photons of a photon map in a balanced kd-tree, queried
// for the k nearest photons within a maximum radius.
//
// The tree is left-balanced and stored implicitly in heap order: node i is
// photons_[i], its children are 2i+1 and 2i+2, and there are no pointers, so
// the tree costs nothing beyond the photons (32 bytes each). Each node splits
// its subtree at the median along the axis of largest extent of the subtree's
// bounding box; the axis is kept in the photon's two spare bits. Building is
// O(n log n) (one nth_element and one bounding box per subtree), in the
// input's own storage: the photons are partitioned in place and then permuted
// into heap order, with 4 bytes per photon of scratch.
//
// Queries walk the tree with a fixed stack of far subtrees (the depth is at
// most 31 for 32-bit indices), allocate nothing beyond the caller's output
// vector, and only read the tree, so any number of threads may query at once.

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "integrators/photon.h"

namespace candela {

struct PhotonNeighbour {
  std::uint32_t index;  // into the tree (tree[index]), not into the input vector
  float distance2;      // squared distance to the query point
};

// The squared distance a query compares, as one expression, so a brute-force
// check can reproduce it to the bit.
inline float photon_distance2(const glm::vec3& a, const glm::vec3& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

class PhotonKdTree {
 public:
  PhotonKdTree() = default;
  // Reorders the photons into the tree (the input order is not kept).
  explicit PhotonKdTree(std::vector<Photon> photons);

  // The (at most) k photons nearest to p with distance2 <= max_radius^2, as a
  // max-heap on distance2 (std::make_heap order: out.front() is the farthest,
  // whose distance2 is the gathered disc's squared radius). out is cleared
  // first. Ties at the k-th distance are broken arbitrarily. max_radius may be
  // 0 (photons exactly at p) or infinite; k = 0 or an empty tree gives nothing.
  void knn(const glm::vec3& p, std::size_t k, float max_radius, std::vector<PhotonNeighbour>& out) const;

  const Photon& operator[](std::uint32_t i) const { return photons_[i]; }
  std::size_t size() const { return photons_.size(); }
  bool empty() const { return photons_.empty(); }
  // Memory the tree holds: the photons, nothing else.
  std::size_t bytes() const { return photons_.capacity() * sizeof(Photon); }
  const std::vector<Photon>& photons() const { return photons_; }

 private:
  std::vector<Photon> photons_;  // heap order
};

}  // namespace candela
