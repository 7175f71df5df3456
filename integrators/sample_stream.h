#pragma once
// Deterministic sample values for one path: a counter-based generator, so a
// pixel's samples depend only on (seed, pixel, sample index, dimension) and
// never on which thread renders it or in which order, nor on how a run is
// split into parts.
//
// Two samplers (sampler_kind.h):
// - owen_sobol: each sample set (the pixel offset, 2-D; the hero wavelength,
//   1-D; each next_1d() and next_2d() call) is an independently scrambled and
//   shuffled Owen-Sobol' sequence over the sample index (owen_sobol.h), seeded
//   by a hash of (seed, pixel, set): Burley's padding, under which a pixel's
//   first 2^k samples are a (0, k, 2)-net in every 2-D set and stratified in
//   every 1-D set. A set means the same thing in every sample of a pixel
//   because the path tracer calls begin_vertex(depth) at each vertex: the
//   calls after it are numbered from a base fixed by the depth, whatever the
//   earlier vertices consumed (next-event estimation skipped at a specular
//   vertex, roulette not drawn).
// - independent_lattice: the pixel offset and hero wavelength from rank-1
//   lattices (the R2 and R1 sequences of Roberts 2018) with a per-pixel
//   Cranley-Patterson rotation; every further dimension an independent hash.
//   begin_vertex does nothing. The default, for the integrators that draw
//   their own sample numbering (probes, photon mapping, SPPM).
//
// The per-vertex accessors (the constructor, begin_vertex, prefetch, next_1d,
// next_2d) are defined here, inline: a path calls them several times per
// bounce, and a call into another translation unit costs more than the hash
// itself.

#include <cstdint>
#include <glm/vec2.hpp>

#include "integrators/owen_sobol.h"
#include "integrators/sampler_kind.h"

namespace candela {

// A 64-bit mixing function (SplitMix64's finaliser).
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample_index,
               SamplerKind kind = SamplerKind::independent_lattice)
      : pixel_key_(mix64(mix64(seed) ^ pixel)),
        key_(mix64(pixel_key_ ^ sample_index)),
        index_(sample_index),
        sobol_(kind == SamplerKind::owen_sobol),
        index_reversed_(sobol_ ? owen::reverse_bits(static_cast<std::uint32_t>(sample_index)) : 0) {}

  glm::vec2 pixel_offset() const;  // in [0,1)^2, stratified over sample_index
  double wavelength_u() const;     // in [0,1), stratified over sample_index

  // The start of path vertex `depth` (0: the camera ray's hit): with owen_sobol
  // the next calls use the sets numbered from this vertex's own base (up to
  // 2^16 calls a vertex).
  void begin_vertex(int depth) {
    if (sobol_) base_ = dimension_ = (static_cast<std::uint64_t>(depth) + 1) << 16;
  }
  // A hint that changes no value: with owen_sobol, computes now the set that the offset-th call after
  // begin_vertex will draw (a next_1d takes its x), so that its chain of hashes runs while the caller does
  // other work, such as casting the vertex's ray, instead of when the value is needed. The last kPrefetched
  // sets are kept; a call for any other set computes it as before. Nothing with independent_lattice.
  void prefetch(int offset) {
    if (!sobol_) return;
    const std::uint64_t set = base_ + static_cast<std::uint64_t>(offset);
    Prefetched& slot = prefetched_[next_slot_];
    next_slot_ = (next_slot_ + 1) % kPrefetched;
    slot.set = set;
    slot.point = sobol_point(set);
  }
  // Uniforms in [0, 1).
  float next_1d() {
    ++dimension_;
    if (sobol_) {
      if (const owen::Point2* p = find_prefetched(dimension_)) return owen::to_unit_float(p->x);
      const std::uint64_t h = set_hash(dimension_);
      return owen::to_unit_float(owen::scrambled_sobol_1d_reversed_index(index_reversed_, static_cast<std::uint32_t>(h),
                                                                         static_cast<std::uint32_t>(h >> 32)));
    }
    return to_unit_float(mix64(key_ ^ (0x632be59bd9b4e019ULL * dimension_)));
  }
  // Moves past the next 1-D value without computing it, as next_1d() would (for a value that would be ignored).
  void skip_1d() { ++dimension_; }
  glm::vec2 next_2d() {
    if (sobol_) return sobol_2d(++dimension_);
    const float a = next_1d();
    return {a, next_1d()};
  }

 private:
  // The fixed set numbers of the pixel offset and the wavelength (beyond any vertex's).
  static constexpr std::uint64_t kPixelSet = ~std::uint64_t{0}, kWavelengthSet = ~std::uint64_t{0} - 1;

  // The top 24 bits as a float in [0, 1) (exact: 24 bits fit the significand).
  static float to_unit_float(std::uint64_t x) {
    const float f = static_cast<float>(x >> 40) * 0x1.0p-24f;
    return f < 1.0f ? f : 0x1.fffffep-1f;
  }
  std::uint64_t set_hash(std::uint64_t set) const { return mix64(pixel_key_ ^ (0xd1b54a32d192ed03ULL * set)); }
  // The sample index's low 32 bits, bit-reversed (owen_sobol: a pixel's first 2^32 samples).
  std::uint32_t sobol_index_reversed() const { return index_reversed_; }
  owen::Point2 sobol_point(std::uint64_t set) const {
    const std::uint64_t h = set_hash(set);
    // The third seed from the high half of h times an odd constant: it mixes all 64 bits of h.
    return owen::scrambled_sobol_2d_reversed_index(index_reversed_, static_cast<std::uint32_t>(h),
                                                   static_cast<std::uint32_t>(h >> 32),
                                                   static_cast<std::uint32_t>((h * 0x9e3779b97f4a7c15ULL) >> 32));
  }
  const owen::Point2* find_prefetched(std::uint64_t set) const {
    for (const Prefetched& slot : prefetched_)
      if (slot.set == set) return &slot.point;
    return nullptr;
  }
  glm::vec2 sobol_2d(std::uint64_t set) const {
    const owen::Point2* q = find_prefetched(set);
    const owen::Point2 p = q ? *q : sobol_point(set);
    return {owen::to_unit_float(p.x), owen::to_unit_float(p.y)};
  }

  std::uint64_t pixel_key_;  // declared before key_, which is derived from it
  std::uint64_t key_;
  std::uint64_t index_;
  std::uint64_t dimension_ = 0;
  std::uint64_t base_ = 0;  // the current vertex's first set, less one
  // Prefetched points, by set; set 0 is never drawn (each call draws the set after dimension_).
  struct Prefetched {
    std::uint64_t set = 0;
    owen::Point2 point{};
  };
  static constexpr int kPrefetched = 2;
  Prefetched prefetched_[kPrefetched];
  int next_slot_ = 0;
  bool sobol_;
  std::uint32_t index_reversed_;  // after sobol_, from which it is set
};

}  // namespace candela
