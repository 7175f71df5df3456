#pragma once
// A share of a run's samples: the sample indices [begin, end) of every pixel or
// probe point (or, for the pass-based integrators, the passes [begin, end)).
// Sampling is counter-based (sample_stream.h, pass_wavelengths.h), so sample i
// is the same whichever process computes it: the N parts of a split run
// together are exactly the samples of one run with the same seed.

#include <cstdint>

namespace candela {

struct SampleRange {
  std::uint64_t begin = 0, end = 0;
  std::uint64_t count() const { return end - begin; }
};

// Part k (0-based) of n of total samples: [floor(k total / n), floor((k + 1) total / n)).
// The parts are disjoint, cover [0, total) and differ in size by at most one.
inline SampleRange part_range(std::uint64_t total, std::uint64_t k, std::uint64_t n) {
  // floor(k total / n) = k q + floor(k r / n) with total = q n + r, without overflow for n < 2^32.
  const std::uint64_t q = total / n, r = total % n;
  const auto start = [&](std::uint64_t i) { return i * q + i * r / n; };
  return {start(k), start(k + 1)};
}

}  // namespace candela
