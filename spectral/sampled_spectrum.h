#pragma once
// SampledSpectrum: the values of a spectral quantity (radiance, throughput,
// flux, a reflectance) at the kSpectrumSamples wavelengths a path carries.
//
// Stored as one SIMD vector (GCC/Clang vector extension: an SSE register for
// the 4 samples), so that the arithmetic below is one instruction per
// operation and, just as important, a SampledSpectrum is passed and returned
// in one register. With a std::array<float, 4> member the x86-64 calling
// convention split it into two 8-byte halves (two registers), which every
// caller stored and reloaded as 16 bytes: a store-forwarding stall on each
// BSDF and spectrum call. Every operation is lane by lane, IEEE single
// precision, in the order of the scalar loops it replaced, so the values are
// bit for bit the same.

#include <algorithm>
#include <array>
#include <cmath>

#include "spectral/wavelength_range.h"

namespace candela {

class SampledSpectrum {
 public:
  static constexpr int kSize = kSpectrumSamples;
  static_assert((kSize & (kSize - 1)) == 0, "a SIMD vector holds a power of two of floats");
  using Vector = float __attribute__((vector_size(sizeof(float) * kSize)));

  constexpr SampledSpectrum() : v_{} {}
  explicit SampledSpectrum(float c) : v_{} {
    for (int i = 0; i < kSize; ++i) v_[i] = c;
  }
  explicit SampledSpectrum(const std::array<float, kSize>& v) : v_{} {
    for (int i = 0; i < kSize; ++i) v_[i] = v[i];
  }
  // From the SIMD vector itself (an SSE __m128 converts to it), without a trip through memory.
  static SampledSpectrum from_vector(Vector v) {
    SampledSpectrum s;
    s.v_ = v;
    return s;
  }

  float operator[](int i) const { return v_[i]; }
  // A reference to one lane. GCC binds it to the vector element directly; Clang does not allow that, so there it
  // goes through a pointer to the elements (vector types alias their element type in both compilers).
#if defined(__clang__)
  float& operator[](int i) { return reinterpret_cast<float*>(&v_)[i]; }
#else
  float& operator[](int i) { return v_[i]; }
#endif

  SampledSpectrum& operator+=(const SampledSpectrum& o) {
    v_ += o.v_;
    return *this;
  }
  SampledSpectrum& operator-=(const SampledSpectrum& o) {
    v_ -= o.v_;
    return *this;
  }
  SampledSpectrum& operator*=(const SampledSpectrum& o) {
    v_ *= o.v_;
    return *this;
  }
  SampledSpectrum& operator*=(float s) {
    v_ *= s;
    return *this;
  }
  // Plain division; use safe_div where the divisor may be zero.
  SampledSpectrum& operator/=(const SampledSpectrum& o) {
    v_ /= o.v_;
    return *this;
  }
  SampledSpectrum& operator/=(float s) {
    const float inv = 1.0f / s;
    v_ *= inv;
    return *this;
  }

  friend SampledSpectrum operator+(SampledSpectrum a, const SampledSpectrum& b) { return a += b; }
  friend SampledSpectrum operator-(SampledSpectrum a, const SampledSpectrum& b) { return a -= b; }
  friend SampledSpectrum operator*(SampledSpectrum a, const SampledSpectrum& b) { return a *= b; }
  friend SampledSpectrum operator*(SampledSpectrum a, float s) { return a *= s; }
  friend SampledSpectrum operator*(float s, SampledSpectrum a) { return a *= s; }
  friend SampledSpectrum operator/(SampledSpectrum a, const SampledSpectrum& b) { return a /= b; }
  friend SampledSpectrum operator/(SampledSpectrum a, float s) { return a /= s; }
  friend bool operator==(const SampledSpectrum& a, const SampledSpectrum& b) {
    for (int i = 0; i < kSize; ++i)
      if (!(a.v_[i] == b.v_[i])) return false;
    return true;
  }

  // Component-wise a / b with 0 wherever b == 0 (a pdf of zero means "no contribution").
  friend SampledSpectrum safe_div(SampledSpectrum a, const SampledSpectrum& b) {
    for (int i = 0; i < kSize; ++i) a.v_[i] = b.v_[i] != 0.0f ? a.v_[i] / b.v_[i] : 0.0f;
    return a;
  }

  bool is_black() const {
    for (int i = 0; i < kSize; ++i)
      if (v_[i] != 0.0f) return false;
    return true;
  }
  bool is_finite() const {
    for (int i = 0; i < kSize; ++i)
      if (!std::isfinite(v_[i])) return false;
    return true;
  }
  // As std::min_element / std::max_element pick them (the first extreme; NaN compares false).
  float min_value() const {
    float m = v_[0];
    for (int i = 1; i < kSize; ++i)
      if (v_[i] < m) m = v_[i];
    return m;
  }
  float max_value() const {
    float m = v_[0];
    for (int i = 1; i < kSize; ++i)
      if (m < v_[i]) m = v_[i];
    return m;
  }
  float average() const {
    float s = 0.0f;
    for (int i = 0; i < kSize; ++i) s += v_[i];
    return s / static_cast<float>(kSize);
  }

  std::array<float, kSize> values() const {
    std::array<float, kSize> a;
    for (int i = 0; i < kSize; ++i) a[i] = v_[i];
    return a;
  }

 private:
  Vector v_;
};

inline SampledSpectrum sqrt(SampledSpectrum s) {
  for (int i = 0; i < SampledSpectrum::kSize; ++i) s[i] = std::sqrt(std::max(0.0f, s[i]));
  return s;
}
inline SampledSpectrum exp(SampledSpectrum s) {
  for (int i = 0; i < SampledSpectrum::kSize; ++i) s[i] = std::exp(s[i]);
  return s;
}
inline SampledSpectrum clamp(SampledSpectrum s, float lo, float hi) {
  for (int i = 0; i < SampledSpectrum::kSize; ++i) s[i] = std::clamp(s[i], lo, hi);
  return s;
}

}  // namespace candela
