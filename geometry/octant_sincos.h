#pragma once
// Sine and cosine of an angle in [-pi/4, pi/4] (one octant of the circle),
// without a call into libm: the minimax polynomials of the Cephes library's
// sinf / cosf kernels (S. L. Moshier, "Methods and Programs for Mathematical
// Functions", 1989; Cephes sinf.c), which need no range reduction on this
// interval. Both are faithfully rounded there (measured against double
// precision over 2^24 evenly spaced angles: at most 0.81 ulp for sin, 0.99 ulp
// for cos), against libm's correctly rounded-looking ~0.5 ulp.
//
// Warps whose angle is already confined to an octant (the concentric disk
// mapping) use it in place of std::sin / std::cos.

namespace candela {

struct SinCos {
  float sin = 0.0f;
  float cos = 1.0f;
};

// x in [-pi/4, pi/4]; outside that interval the error grows quickly.
inline SinCos octant_sincos(float x) {
  const float z = x * x;
  SinCos r;
  r.sin = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * x + x;
  r.cos = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z - 0.5f * z + 1.0f;
  return r;
}

}  // namespace candela
