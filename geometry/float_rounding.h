#pragma once
// Tools for conservative floating-point error bounds: Higham's gamma_n bound
// on n successive roundings, and stepping to the adjacent representable float.

#include <cmath>
#include <limits>

namespace candela {

// Unit roundoff of float, 2^-24.
inline constexpr float kFloatUnitRoundoff = std::numeric_limits<float>::epsilon() * 0.5f;

// gamma_n = n u / (1 - n u): bounds the relative error of n float operations.
constexpr float gamma_bound(int n) {
  const float nu = static_cast<float>(n) * kFloatUnitRoundoff;
  return nu / (1.0f - nu);
}

inline float next_float_up(float v) {
  return std::nextafter(v, std::numeric_limits<float>::infinity());
}
inline float next_float_down(float v) {
  return std::nextafter(v, -std::numeric_limits<float>::infinity());
}

}  // namespace candela
