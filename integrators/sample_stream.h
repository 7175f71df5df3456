#pragma once
// Deterministic sample values for one path: a counter-based generator, so a
// pixel's samples depend only on (seed, pixel, sample index, dimension) and
// never on which thread renders it or in which order.
//
// The first dimensions of each sample (the pixel offset, 2D, and the hero
// wavelength, 1D) come from low-discrepancy rank-1 lattices (the R2 and R1
// sequences of Roberts 2018, generalised golden ratios) with a per-pixel
// Cranley-Patterson rotation, so that across a pixel's samples they are
// stratified; every further dimension is an independent hash.
//
// The per-vertex accessors (the constructor, next_1d, next_2d) are defined
// here, inline: a path calls them several times per bounce, and a call into
// another translation unit costs more than the hash itself.

#include <cstdint>
#include <glm/vec2.hpp>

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
  SampleStream(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample_index)
      : pixel_key_(mix64(mix64(seed) ^ pixel)), key_(mix64(pixel_key_ ^ sample_index)), index_(sample_index) {}

  glm::vec2 pixel_offset() const;  // in [0,1)^2, stratified over sample_index
  double wavelength_u() const;     // in [0,1), stratified over sample_index
  // Independent uniforms in [0, 1).
  float next_1d() { return to_unit_float(mix64(key_ ^ (0x632be59bd9b4e019ULL * ++dimension_))); }
  glm::vec2 next_2d() {
    const float a = next_1d();
    return {a, next_1d()};
  }

 private:
  // The top 24 bits as a float in [0, 1) (exact: 24 bits fit the significand).
  static float to_unit_float(std::uint64_t x) {
    const float f = static_cast<float>(x >> 40) * 0x1.0p-24f;
    return f < 1.0f ? f : 0x1.fffffep-1f;
  }

  std::uint64_t pixel_key_;  // declared before key_, which is derived from it
  std::uint64_t key_;
  std::uint64_t index_;
  std::uint32_t dimension_ = 0;
};

}  // namespace candela
