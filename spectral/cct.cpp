#include "spectral/cct.h"

#include <cmath>

#include "spectral/blackbody.h"

namespace candela {

Uv cie1960_uv(const Chromaticity& c) {
  const double d = -2.0 * c.x + 12.0 * c.y + 3.0;
  return {4.0 * c.x / d, 6.0 * c.y / d};
}

Chromaticity planckian_chromaticity(double kelvin) { return chromaticity(spectrum_to_xyz(blackbody_spectrum(kelvin))); }

namespace {

constexpr double kMinK = 500.0, kMaxK = 1e6;

double distance2(const Uv& a, double kelvin) {
  const Uv p = cie1960_uv(planckian_chromaticity(kelvin));
  return (a.u - p.u) * (a.u - p.u) + (a.v - p.v) * (a.v - p.v);
}

}  // namespace

CctResult correlated_colour_temperature(const Chromaticity& xy) {
  const Uv target = cie1960_uv(xy);
  // Coarse scan in mired-like log spacing, then golden-section refinement.
  const int n = 120;
  const double l0 = std::log(kMinK), l1 = std::log(kMaxK);
  int best = 0;
  double best_d = INFINITY;
  for (int i = 0; i <= n; ++i) {
    const double d = distance2(target, std::exp(l0 + (l1 - l0) * i / n));
    if (d < best_d) best_d = d, best = i;
  }
  double a = l0 + (l1 - l0) * std::max(0, best - 1) / n;
  double b = l0 + (l1 - l0) * std::min(n, best + 1) / n;
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = distance2(target, std::exp(c)), fd = distance2(target, std::exp(d));
  while (b - a > 1e-10) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - phi * (b - a);
      fc = distance2(target, std::exp(c));
    } else {
      a = c, c = d, fc = fd;
      d = a + phi * (b - a);
      fd = distance2(target, std::exp(d));
    }
  }
  CctResult r;
  r.kelvin = std::exp(0.5 * (a + b));
  const Uv p = cie1960_uv(planckian_chromaticity(r.kelvin));
  // Sign: positive when the point lies on the side of the locus away from the
  // purple line (above it in the (u, v) diagram).
  const Uv q = cie1960_uv(planckian_chromaticity(r.kelvin * 1.0001));
  const double cross = (q.u - p.u) * (target.v - p.v) - (q.v - p.v) * (target.u - p.u);
  r.duv = std::copysign(std::sqrt((target.u - p.u) * (target.u - p.u) + (target.v - p.v) * (target.v - p.v)), -cross);
  // CIE 15: a CCT is not meaningful farther than 0.05 from the locus.
  r.valid = r.kelvin > kMinK * 1.001 && r.kelvin < kMaxK * 0.999 && std::abs(r.duv) <= 0.05;
  return r;
}

}  // namespace candela
