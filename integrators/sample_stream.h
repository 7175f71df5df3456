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

#include <cstdint>
#include <glm/vec2.hpp>

namespace candela {

class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample_index);

  glm::vec2 pixel_offset() const;  // in [0,1)^2, stratified over sample_index
  double wavelength_u() const;     // in [0,1), stratified over sample_index
  float next_1d();                 // independent uniforms in [0, 1)
  glm::vec2 next_2d();

 private:
  std::uint64_t key_;
  std::uint64_t pixel_key_;
  std::uint64_t index_;
  std::uint32_t dimension_ = 0;
};

// A 64-bit mixing function (SplitMix64's finaliser).
std::uint64_t mix64(std::uint64_t x);

}  // namespace candela
