#include "integrators/sample_stream.h"

#include <cmath>

namespace candela {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

namespace {

double to_unit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }
float to_unit_float(std::uint64_t x) {
  const float f = static_cast<float>(x >> 40) * 0x1.0p-24f;
  return f < 1.0f ? f : 0x1.fffffep-1f;
}

// The generalised golden ratio phi_d: the positive root of x^(d+1) = x + 1 (Newton).
double golden(int d) {
  double x = 2.0;
  for (int i = 0; i < 64; ++i) {
    const double f = std::pow(x, d + 1) - x - 1.0, df = (d + 1) * std::pow(x, d) - 1.0;
    x -= f / df;
  }
  return x;
}

double frac(double x) { return x - std::floor(x); }

}  // namespace

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample_index)
    : key_(mix64(mix64(mix64(seed) ^ pixel) ^ sample_index)), pixel_key_(mix64(mix64(seed) ^ pixel)),
      index_(sample_index) {}

namespace {

// The lattices' generators, computed once: 1/phi_2, 1/phi_2^2 (R2) and 1/phi_1 (R1).
struct Lattices {
  double g2 = golden(2), g1 = golden(1);
  double a1 = 1.0 / g2, a2 = 1.0 / (g2 * g2), a_lambda = 1.0 / g1;
};
const Lattices& lattices() {
  static const Lattices l;
  return l;
}

}  // namespace

glm::vec2 SampleStream::pixel_offset() const {
  const Lattices& l = lattices();
  const double i = static_cast<double>(index_);
  return {static_cast<float>(frac(to_unit(mix64(pixel_key_ + 1)) + i * l.a1)) * 0.99999994f,
          static_cast<float>(frac(to_unit(mix64(pixel_key_ + 2)) + i * l.a2)) * 0.99999994f};
}

double SampleStream::wavelength_u() const {
  return frac(to_unit(mix64(pixel_key_ + 3)) + static_cast<double>(index_) * lattices().a_lambda);
}

float SampleStream::next_1d() { return to_unit_float(mix64(key_ ^ (0x632be59bd9b4e019ULL * ++dimension_))); }

glm::vec2 SampleStream::next_2d() {
  const float a = next_1d();
  return {a, next_1d()};
}

}  // namespace candela
