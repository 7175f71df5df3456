#include "integrators/visible_point_grid.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace candela {
namespace {

// Cube coordinates are computed in double from the float positions and kept
// within +-2^62, so that neighbours (c - 1, c + 1) never overflow. Coordinates
// that large only arise where adjacent floats are many cubes apart, and there
// a point within reach of x along an axis has x's very coordinate on it.
constexpr double kCoordinateLimit = 0x1.0p62;

std::int64_t cube_coordinate(double v, double inverse_cell_size) {
  const double c = std::floor(v * inverse_cell_size);
  return static_cast<std::int64_t>(std::clamp(c, -kCoordinateLimit, kCoordinateLimit));
}

// A cube's slot. The coordinates are first combined linearly with three large
// odd constants, which sends distinct nearby cubes to distinct 64-bit values
// (a clash needs k1 dx + k2 dy + k3 dz = 0 modulo 2^64), and then mixed by
// MurmurHash3's 64-bit finaliser, a bijection that makes every output bit
// depend on every input bit; the table takes the low bits.
std::uint64_t cube_hash(std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull +
                    static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full +
                    static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Resizes v to n elements, keeping its storage when it holds n and at most
// about twice n, and otherwise reallocating to fit exactly.
template <class T>
void fit(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n || v.capacity() / 2 > n) {
    std::vector<T> fresh;
    fresh.reserve(n);
    v.swap(fresh);
  }
  v.resize(n);
}

}  // namespace

void VisiblePointGrid::build(std::span<const glm::vec3> positions, std::span<const float> radii,
                             const VisiblePointGridSettings& settings) {
  if (positions.size() != radii.size()) {
    throw std::invalid_argument("VisiblePointGrid: positions and radii differ in length");
  }
  if (positions.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("VisiblePointGrid: more than 2^32 - 1 points");
  }
  if (!(settings.cell_size >= 0.0f) || std::isinf(settings.cell_size)) {
    throw std::invalid_argument("VisiblePointGrid: the cell size must be finite and >= 0");
  }
  const auto kept = [&](std::size_t j) { return radii[j] > 0.0f && finite(positions[j]); };

  float largest = 0.0f;
  std::size_t count = 0;
  for (std::size_t j = 0; j < radii.size(); ++j) {
    const float r = radii[j];
    if (!(r >= 0.0f) || std::isinf(r)) {
      throw std::invalid_argument("VisiblePointGrid: a radius is negative or not finite");
    }
    if (kept(j)) largest = std::max(largest, r), ++count;
  }

  // The query box's half side: R, plus a relative margin for the rounding of
  // the float distance test (which may accept a point a few ulps beyond its
  // radius) and an absolute one for radii whose squares are subnormal or zero.
  reach_ = static_cast<double>(largest) * (1.0 + 0x1.0p-16) + 0x1.0p-70;
  // A side a hair above 2 reach_ (or reach_) keeps the box within 2 (or 3)
  // cubes per axis despite the rounding of the box's ends.
  const double given = static_cast<double>(settings.cell_size);
  cell_size_ = given > 0.0 ? std::max(given, reach_ * (1.0 + 0x1.0p-20)) : 2.0 * reach_ * (1.0 + 0x1.0p-20);
  inverse_cell_size_ = 1.0 / cell_size_;

  const std::size_t requested = settings.table_size > 0 ? settings.table_size : std::max<std::size_t>(count, 1);
  const std::size_t table = std::bit_ceil(std::min<std::size_t>(requested, std::size_t{1} << 31));
  slot_mask_ = table - 1;

  const auto slot_of = [&](const glm::vec3& p) {
    return static_cast<std::uint32_t>(cube_hash(cube_coordinate(p.x, inverse_cell_size_),
                                                cube_coordinate(p.y, inverse_cell_size_),
                                                cube_coordinate(p.z, inverse_cell_size_)) &
                                      slot_mask_);
  };

  // Counting sort into slots. First each slot's count, then running sums so
  // that slot_begin_[s] is where slot s ends; the scatter fills each slot from
  // its end down, which leaves slot_begin_[s] at the slot's start. Going over
  // the points backwards keeps each slot's points in input order.
  fit(slot_begin_, table + 1);
  std::fill(slot_begin_.begin(), slot_begin_.end(), 0u);
  for (std::size_t j = 0; j < positions.size(); ++j) {
    if (kept(j)) ++slot_begin_[slot_of(positions[j])];
  }
  std::uint32_t sum = 0;
  for (std::size_t s = 0; s < table; ++s) sum = slot_begin_[s] += sum;
  slot_begin_[table] = sum;

  fit(points_, count);
  for (std::size_t j = positions.size(); j-- > 0;) {
    if (!kept(j)) continue;
    const glm::vec3& p = positions[j];
    points_[--slot_begin_[slot_of(p)]] = {p, radii[j] * radii[j], static_cast<std::uint32_t>(j)};
  }
}

std::size_t VisiblePointGrid::slots_near(const glm::vec3& x,
                                         std::array<std::uint32_t, kMaxSlotsPerQuery>& slots) const {
  if (points_.empty() || !finite(x)) return 0;
  // Per axis, the cubes the box x +- reach_ meets, kept within one cube of x's
  // own (which only matters where rounding at huge coordinates would widen the
  // range: the side is at least reach_, so the box never spans more).
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double v = x[a];
    const std::int64_t c = cube_coordinate(v, inverse_cell_size_);
    lo[a] = std::max(cube_coordinate(v - reach_, inverse_cell_size_), c - 1);
    hi[a] = std::min(cube_coordinate(v + reach_, inverse_cell_size_), c + 1);
  }
  std::size_t count = 0;
  for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
      for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
        const auto slot = static_cast<std::uint32_t>(cube_hash(i, j, k) & slot_mask_);
        // Cubes sharing a slot: read the slot once.
        if (std::find(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(count), slot) ==
            slots.begin() + static_cast<std::ptrdiff_t>(count)) {
          slots[count++] = slot;
        }
      }
    }
  }
  return count;
}

}  // namespace candela
