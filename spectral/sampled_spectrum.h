#pragma once
// SampledSpectrum: the values of a spectral quantity (radiance, throughput,
// flux, a reflectance) at the kSpectrumSamples wavelengths a path carries.

#include <algorithm>
#include <array>
#include <cmath>

#include "spectral/wavelength_range.h"

namespace candela {

class SampledSpectrum {
 public:
  static constexpr int kSize = kSpectrumSamples;

  constexpr SampledSpectrum() : v_{} {}
  constexpr explicit SampledSpectrum(float c) : v_{} { v_.fill(c); }
  constexpr explicit SampledSpectrum(const std::array<float, kSize>& v) : v_(v) {}

  constexpr float operator[](int i) const { return v_[i]; }
  constexpr float& operator[](int i) { return v_[i]; }

  constexpr SampledSpectrum& operator+=(const SampledSpectrum& o) {
    for (int i = 0; i < kSize; ++i) v_[i] += o.v_[i];
    return *this;
  }
  constexpr SampledSpectrum& operator-=(const SampledSpectrum& o) {
    for (int i = 0; i < kSize; ++i) v_[i] -= o.v_[i];
    return *this;
  }
  constexpr SampledSpectrum& operator*=(const SampledSpectrum& o) {
    for (int i = 0; i < kSize; ++i) v_[i] *= o.v_[i];
    return *this;
  }
  constexpr SampledSpectrum& operator*=(float s) {
    for (auto& x : v_) x *= s;
    return *this;
  }
  // Plain division; use safe_div where the divisor may be zero.
  constexpr SampledSpectrum& operator/=(const SampledSpectrum& o) {
    for (int i = 0; i < kSize; ++i) v_[i] /= o.v_[i];
    return *this;
  }
  constexpr SampledSpectrum& operator/=(float s) {
    const float inv = 1.0f / s;
    for (auto& x : v_) x *= inv;
    return *this;
  }

  friend constexpr SampledSpectrum operator+(SampledSpectrum a, const SampledSpectrum& b) { return a += b; }
  friend constexpr SampledSpectrum operator-(SampledSpectrum a, const SampledSpectrum& b) { return a -= b; }
  friend constexpr SampledSpectrum operator*(SampledSpectrum a, const SampledSpectrum& b) { return a *= b; }
  friend constexpr SampledSpectrum operator*(SampledSpectrum a, float s) { return a *= s; }
  friend constexpr SampledSpectrum operator*(float s, SampledSpectrum a) { return a *= s; }
  friend constexpr SampledSpectrum operator/(SampledSpectrum a, const SampledSpectrum& b) { return a /= b; }
  friend constexpr SampledSpectrum operator/(SampledSpectrum a, float s) { return a /= s; }
  friend constexpr bool operator==(const SampledSpectrum&, const SampledSpectrum&) = default;

  // Component-wise a / b with 0 wherever b == 0 (a pdf of zero means "no contribution").
  friend constexpr SampledSpectrum safe_div(SampledSpectrum a, const SampledSpectrum& b) {
    for (int i = 0; i < kSize; ++i) a.v_[i] = b.v_[i] != 0.0f ? a.v_[i] / b.v_[i] : 0.0f;
    return a;
  }

  constexpr bool is_black() const {
    return std::all_of(v_.begin(), v_.end(), [](float x) { return x == 0.0f; });
  }
  bool is_finite() const {
    return std::all_of(v_.begin(), v_.end(), [](float x) { return std::isfinite(x); });
  }
  constexpr float min_value() const { return *std::min_element(v_.begin(), v_.end()); }
  constexpr float max_value() const { return *std::max_element(v_.begin(), v_.end()); }
  constexpr float average() const {
    float s = 0.0f;
    for (float x : v_) s += x;
    return s / static_cast<float>(kSize);
  }

  const std::array<float, kSize>& values() const { return v_; }

 private:
  std::array<float, kSize> v_;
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
