#include "spectral/dense_spectrum.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "spectral/wavelength_range.h"

namespace candela {
namespace {

// Grid steps tried, coarsest first: 1 nm down to 1/16 nm.
constexpr int kFinestSubdivision = 16;

// Where the table may hold the spectrum: its domain within the transported range.
struct Interval {
  double lo, hi;
};

Interval grid_interval(const Spectrum& s) {
  const SpectralDomain d = s.domain();
  return {std::max(kLambdaMin, d.lo), std::min(kLambdaMax, d.hi)};
}

bool vanishes_outside(const Spectrum& s, const Interval& g, double step) {
  const auto zero_on = [&](double a, double b) {
    if (!(a < b)) return true;
    const auto n = static_cast<std::size_t>(std::ceil((b - a) / step));
    for (std::size_t k = 0; k <= n; ++k) {
      const double x = std::min(b, a + static_cast<double>(k) * step);
      if (x >= g.lo && x <= g.hi) continue;  // the table's own interval
      if (s(x) != 0.0) return false;
    }
    return true;
  };
  // Just outside the ends too (a tabulated spectrum stops right after its last sample).
  const double eps_lo = g.lo * 1e-12, eps_hi = g.hi * 1e-12;
  if (g.lo > kLambdaMin && s(g.lo - eps_lo) != 0.0) return false;
  if (g.hi < kLambdaMax && s(g.hi + eps_hi) != 0.0) return false;
  return zero_on(kLambdaMin, g.lo) && zero_on(g.hi, kLambdaMax);
}

}  // namespace

DenseSpectrum::DenseSpectrum() : DenseSpectrum(Spectrum()) {}

double DenseSpectrum::outside(double nm) const {
  if (zero_outside_ && nm >= kLambdaMin && nm <= kLambdaMax) return 0.0;
  return exact_(nm);
}

DenseSpectrum::DenseSpectrum(Spectrum spectrum) : exact_(std::move(spectrum)) {
  const Interval g = grid_interval(exact_);
  const double fine_step = 1.0 / (4.0 * kFinestSubdivision);
  if (!(g.lo < g.hi)) {
    // Nothing of the spectrum lies in the transported range.
    zero_outside_ = vanishes_outside(exact_, {kLambdaMax, kLambdaMax}, fine_step);
    return;
  }
  const std::vector<double> breakpoints = exact_.breakpoints(g.lo, g.hi);
  for (int subdivision = 1; subdivision <= kFinestSubdivision; subdivision *= 2) {
    const double step = 1.0 / subdivision;
    const double cells_real = (g.hi - g.lo) / step;
    const double cells_rounded = std::round(cells_real);
    if (std::abs(cells_real - cells_rounded) > 1e-9 * cells_real) continue;  // the grid must end at g.hi
    const auto cells = static_cast<std::size_t>(cells_rounded);
    if (cells == 0) continue;
    const auto node = [&](std::size_t i) { return i == cells ? g.hi : g.lo + static_cast<double>(i) * step; };
    std::vector<double> cubics(4 * (cells + 1), 0.0);
    double scale = 0.0;
    bool finite = true;
    for (std::size_t i = 0; i < cells; ++i) {
      const double x0 = node(i), x3 = node(i + 1), h = x3 - x0;
      const double f0 = exact_(x0), f1 = exact_(x0 + h / 3.0), f2 = exact_(x0 + 2.0 * h / 3.0), f3 = exact_(x3);
      // The cubic in t through (0, f0), (1/3, f1), (2/3, f2), (1, f3).
      double* c = cubics.data() + 4 * i;
      c[0] = f0;
      c[1] = (-11.0 * f0 + 18.0 * f1 - 9.0 * f2 + 2.0 * f3) / 2.0;
      c[2] = 9.0 * (2.0 * f0 - 5.0 * f1 + 4.0 * f2 - f3) / 2.0;
      c[3] = 9.0 * (-f0 + 3.0 * f1 - 3.0 * f2 + f3) / 2.0;
      for (double f : {f0, f1, f2, f3}) {
        finite = finite && std::isfinite(f);
        scale = std::max(scale, std::abs(f));
      }
    }
    if (!finite) break;
    cubics[4 * cells] = exact_(g.hi);  // the padding cell: the value at hi
    // Install the candidate, then compare it with the exact spectrum.
    cubics_ = std::move(cubics);
    cells_ = cells;
    lo_ = g.lo, hi_ = g.hi, inv_step_ = 1.0 / step;
    const auto matches = [&](double x) {
      if (x < lo_ || x > hi_) return true;
      const double exact = exact_(x);
      return std::abs((*this)(x) - exact) <= kDenseTolerance * std::abs(exact) + 1e-4 * kDenseTolerance * scale;
    };
    bool ok = std::all_of(breakpoints.begin(), breakpoints.end(), matches) && matches(hi_);
    for (std::size_t i = 0; ok && i < cells_; ++i) {
      const double x0 = node(i), h = node(i + 1) - x0;
      // Where the cubic's error term t (t - 1/3) (t - 2/3) (t - 1) peaks (1/2 -+ sqrt(5/36)), and the middle.
      ok = matches(x0) && matches(x0 + 0.1273 * h) && matches(x0 + 0.5 * h) && matches(x0 + 0.8727 * h);
    }
    if (ok) {
      zero_outside_ = vanishes_outside(exact_, g, fine_step);
      return;
    }
  }
  // No grid reproduces it: evaluate exactly everywhere.
  cubics_.clear();
  cells_ = 0;
  lo_ = 1.0, hi_ = 0.0, inv_step_ = 1.0;
  zero_outside_ = false;
}

}  // namespace candela
