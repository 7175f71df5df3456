#pragma once
// VisiblePointGrid: the visible points of one stochastic progressive photon
// mapping pass (one per pixel, each with its own search radius r_j), indexed
// so that a photon landing at x finds every point j with |x - p_j| <= r_j.
//
// Space is cut into cubes of side cell_size() and each cube's integer
// coordinates are hashed into a table of table_size() slots (a power of two);
// a slot may therefore hold the points of several cubes. Each point goes into
// the slot of the cube holding its centre, once. The slots' points lie in one
// array, slot after slot, put there by a counting sort (count per slot, prefix
// sum, scatter), so there are no per-slot allocations and no pointers: the
// grid holds 20 bytes per point plus 4 bytes per slot, and a rebuild reuses
// that storage.
//
// A query at x reads the cubes that meet the box x +- R, R the largest radius
// (with a hair of margin for rounding; see the .cpp). Any point within its own
// radius of x has its centre in that box, so those cubes hold every answer.
// The cube side defaults to 2R, which makes the box meet at most 2 cubes per
// axis: at most 8 slots, where a side of R would need up to 27 (3 per axis).
// Side R with only the 8 cubes picked by which half of its cube x lies in
// would miss points: along an axis, x at 0.4R in cube [0, R) reads cubes -1 and
// 0, yet a point at 1.1R in cube 1 is 0.7R away. The half rule needs side 2R,
// where all within R of a lower half lies in that cube and the one below; the
// box test used here is that rule stated without halves. Eight lookups over
// (4R)^3 or 27 over (3R)^3: for one SPPM pass of 512x512 points, photon
// queries took about 280 ns with side 2R and 600 ns with side R
// (bench/visible_point_grid_bench.cpp), the same points found.
// Cubes that hash to the same slot are read once: a slot already read in this
// query is skipped, so no point is visited twice.
//
// Radii far apart cost speed, not correctness: one huge radius makes every cube
// huge, and every query then tests many points.
//
// build() is not thread-safe; the queries only read, so once built any number
// of threads may query at once.

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace candela {

struct VisiblePointGridSettings {
  // Cube side; 0 means 2R, R the largest radius (at most 8 cubes a query). A
  // given side is used as is down to R (between R and 2R a query reads up to 27
  // cubes) and raised to R below that, where a query would need more than 3
  // cubes per axis. It must be finite and >= 0.
  float cell_size = 0.0f;
  // Slots in the table, rounded up to a power of two (and capped at 2^31); 0
  // means the smallest power of two >= the number of points kept, between 1x
  // and 2x the points, so the table never has fewer slots than occupied cubes.
  std::size_t table_size = 0;
};

class VisiblePointGrid {
 public:
  // Points with radius 0 or a position with a non-finite coordinate are left
  // out (never visited). Throws std::invalid_argument if the spans differ in
  // length, a radius is negative, NaN or infinite or the settings' cell size is
  // negative or not finite, and std::length_error for
  // 2^32 or more points. Replaces what an earlier build held; the storage is
  // kept when big enough and not more than twice what this build needs, and
  // otherwise reallocated to fit (so bytes() follows the latest build, never
  // the history).
  void build(std::span<const glm::vec3> positions, std::span<const float> radii,
             const VisiblePointGridSettings& settings = {});

  // Calls visit(j) for every point j (an index into build's spans) with
  // visible_point_distance2(x, p_j) <= r_j * r_j, each exactly once, in no
  // particular order. Nothing is visited before the first build.
  template <class Visit>
  void for_each_near(const glm::vec3& x, Visit&& visit) const;

  std::size_t size() const { return points_.size(); }  // points held (the ones not left out)
  bool empty() const { return points_.empty(); }
  double cell_size() const { return cell_size_; }
  std::size_t table_size() const { return slot_begin_.empty() ? 0 : slot_begin_.size() - 1; }
  // Memory held: the two arrays' capacities.
  std::size_t bytes() const {
    return points_.capacity() * sizeof(Point) + slot_begin_.capacity() * sizeof(std::uint32_t);
  }

  // At most 3 cubes per axis meet a query box.
  static constexpr std::size_t kMaxSlotsPerQuery = 27;

 private:
  struct Point {
    glm::vec3 position;
    float radius2;        // r_j * r_j, as the query compares it
    std::uint32_t index;  // j, into build's spans
  };

  // The distinct slots of the cubes meeting the box x +- R; returns how many
  // (0 if the grid is empty or x is not finite).
  std::size_t slots_near(const glm::vec3& x, std::array<std::uint32_t, kMaxSlotsPerQuery>& slots) const;

  std::vector<Point> points_;               // slot after slot
  std::vector<std::uint32_t> slot_begin_;   // slot s is points_[slot_begin_[s], slot_begin_[s + 1])
  double cell_size_ = 0.0;
  double inverse_cell_size_ = 0.0;
  double reach_ = 0.0;                      // R plus margin: the query box's half side
  std::uint64_t slot_mask_ = 0;             // table_size() - 1
};

// The squared distance a query compares, as one expression, so a brute-force
// check can reproduce it to the bit.
inline float visible_point_distance2(const glm::vec3& a, const glm::vec3& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

template <class Visit>
void VisiblePointGrid::for_each_near(const glm::vec3& x, Visit&& visit) const {
  std::array<std::uint32_t, kMaxSlotsPerQuery> slots;
  const std::size_t count = slots_near(x, slots);
  for (std::size_t s = 0; s < count; ++s) {
    const std::uint32_t end = slot_begin_[slots[s] + 1];
    for (std::uint32_t i = slot_begin_[slots[s]]; i < end; ++i) {
      const Point& p = points_[i];
      if (visible_point_distance2(x, p.position) <= p.radius2) visit(p.index);
    }
  }
}

}  // namespace candela
