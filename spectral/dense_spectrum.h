#pragma once
// A spectrum baked for rendering: piecewise cubics on a regular grid over
// the transported range [kLambdaMin, kLambdaMax], so that sampling it at a
// path's wavelengths is an O(1) lookup (an index and a Horner step) instead
// of a virtual call, and for tables a binary search, per wavelength.
//
// Each cell holds the cubic through the spectrum at 0, 1/3, 2/3 and 1 of the
// cell, so a spectrum linear between grid nodes (a table on whole
// nanometres, or on 4 nm like the Cornell box data) is reproduced to
// rounding, and a smooth one (a black body, an RGB upsampling) to ~1e-9 at
// 1 nm. Baking is verified: the grid step is the coarsest of 1, 1/2, ...,
// 1/16 nm at which the cubics match the exact spectrum within
// kDenseTolerance at every breakpoint and at three more points in every cell
// (where the interpolation error of a smooth function peaks). A spectrum no
// grid reproduces (a narrow line, a kink between grid nodes) is not baked
// and is evaluated exactly. Outside the grid the value is zero where the
// spectrum is verified to vanish, exact otherwise.
//
// Immutable once built; safe to share between threads. Integrals and
// photometry keep using the exact Spectrum (spectrum()).

#include <cmath>
#include <cstddef>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"
#include "spectral/wavelength_range.h"

namespace candela {

// Largest error accepted when baking: this much of the exact value, plus 1e-4
// of this much of the spectrum's maximum (for values that are zero or nearly).
inline constexpr double kDenseTolerance = 1e-8;

class DenseSpectrum {
 public:
  DenseSpectrum();  // identically zero
  explicit DenseSpectrum(Spectrum spectrum);

  double operator()(double nm) const {
    if (nm >= lo_ && nm <= hi_) return cubic(nm);
    return outside(nm);
  }
  // The same at the path's wavelengths (identical values), two wavelengths
  // at a time with SSE2 where available.
  SampledSpectrum sample(const SampledWavelengths& lambda) const {
    SampledSpectrum s;
    if (cells_ == 0) {  // not baked
      for (int k = 0; k < SampledSpectrum::kSize; ++k) s[k] = static_cast<float>(outside(lambda[k]));
      return s;
    }
#if defined(__SSE2__)
    static_assert(SampledSpectrum::kSize == 4, "two pairs of lanes");
    const __m128d lo = _mm_set1_pd(lo_), hi = _mm_set1_pd(hi_), inv_step = _mm_set1_pd(inv_step_);
    int outside_lanes = 0;
    // Lanes k and k + 1 in the low half of a float vector, zero outside the table.
    const auto pair = [&](int k) {
      const __m128d nm = _mm_set_pd(lambda[k + 1], lambda[k]);
      const __m128d x = _mm_min_pd(_mm_max_pd(nm, lo), hi);  // clamped; NaN -> lo_
      const __m128d inside = _mm_cmpeq_pd(x, nm);
      outside_lanes |= (~_mm_movemask_pd(inside) & 3) << k;
      const __m128d u = _mm_mul_pd(_mm_sub_pd(x, lo), inv_step);
      const __m128i i = _mm_cvttpd_epi32(u);
      const __m128d t = _mm_sub_pd(u, _mm_cvtepi32_pd(i));
      const double* a = cubics_.data() + 4 * _mm_cvtsi128_si32(i);
      const double* b = cubics_.data() + 4 * _mm_cvtsi128_si32(_mm_shuffle_epi32(i, 1));
      const __m128d a01 = _mm_loadu_pd(a), a23 = _mm_loadu_pd(a + 2), b01 = _mm_loadu_pd(b), b23 = _mm_loadu_pd(b + 2);
      const __m128d c0 = _mm_unpacklo_pd(a01, b01), c1 = _mm_unpackhi_pd(a01, b01);
      const __m128d c2 = _mm_unpacklo_pd(a23, b23), c3 = _mm_unpackhi_pd(a23, b23);
      const __m128d v = _mm_add_pd(c0, _mm_mul_pd(t, _mm_add_pd(c1, _mm_mul_pd(t, _mm_add_pd(c2, _mm_mul_pd(t, c3))))));
      return _mm_cvtpd_ps(_mm_and_pd(v, inside));
    };
    const __m128 f01 = pair(0), f23 = pair(2);
    // The four lanes assembled in a register: written lane by lane, the vector's later load from memory
    // waited on four stores (a store-forwarding stall).
    s = SampledSpectrum::from_vector(_mm_movelh_ps(f01, f23));
    // Outside the table (rare): zero where verified (in the transported range of a spectrum that vanishes
    // there), else exact.
    for (int k = 0; outside_lanes != 0; ++k, outside_lanes >>= 1) {
      if (!(outside_lanes & 1)) continue;
      const double nm = lambda[k];
      if (!(zero_outside_ && nm >= kLambdaMin && nm <= kLambdaMax)) s[k] = static_cast<float>(outside(nm));
    }
#else
    for (int k = 0; k < SampledSpectrum::kSize; ++k) s[k] = static_cast<float>((*this)(lambda[k]));
#endif
    return s;
  }

  const Spectrum& spectrum() const { return exact_; }
  // False when no grid reproduced the spectrum: every lookup is exact.
  bool baked() const { return cells_ > 0; }
  double step_nm() const { return baked() ? 1.0 / inv_step_ : 0.0; }

 private:
  // x in [lo_, hi_], baked only.
  double cubic(double x) const {
    const double u = (x - lo_) * inv_step_;
    const auto i = static_cast<std::ptrdiff_t>(u);  // cells_ at hi_: the padding cell
    const double t = u - static_cast<double>(i);
    const double* c = cubics_.data() + 4 * i;
    return c[0] + t * (c[1] + t * (c[2] + t * c[3]));
  }
  double outside(double nm) const;

  Spectrum exact_;
  // Four coefficients (in t, 0..1 across the cell) per cell from lo_, then
  // one constant cell (the value at hi_), so that the lookup needs no clamp.
  std::vector<double> cubics_;
  std::size_t cells_ = 0;
  // An empty interval (lo_ > hi_) until baked, so that every lookup is exact.
  double lo_ = 1.0, hi_ = 0.0, inv_step_ = 1.0;
  bool zero_outside_ = false;  // zero in the transported range outside [lo_, hi_]
};

}  // namespace candela
