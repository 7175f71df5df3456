#include "spectral/spectral_integration.h"

#include <algorithm>
#include <cmath>

namespace candela {
namespace {

template <class F>
double gauss_legendre_pieces(std::vector<double> nodes, double lo, double hi, F&& f) {
  nodes.push_back(lo);
  nodes.push_back(hi);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  // 3-point Gauss-Legendre on [-1, 1]: nodes 0, +-sqrt(3/5); weights 8/9, 5/9.
  const double g = std::sqrt(0.6);
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double a = nodes[i], b = nodes[i + 1];
    if (a < lo || b > hi) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil(b - a)));  // at most 1 nm each
    const double h = (b - a) / pieces;
    for (int k = 0; k < pieces; ++k) {
      const double c = a + (k + 0.5) * h, r = 0.5 * h;
      total += r * (5.0 / 9.0 * f(c - g * r) + 8.0 / 9.0 * f(c) + 5.0 / 9.0 * f(c + g * r));
    }
  }
  return total;
}

}  // namespace

double integrate(const Spectrum& s, double lo_nm, double hi_nm) {
  if (!(hi_nm > lo_nm)) return 0.0;
  return gauss_legendre_pieces(s.breakpoints(lo_nm, hi_nm), lo_nm, hi_nm, [&](double x) { return s(x); });
}

double integrate_product(const Spectrum& a, const Spectrum& b, double lo_nm, double hi_nm) {
  if (!(hi_nm > lo_nm)) return 0.0;
  std::vector<double> nodes = a.breakpoints(lo_nm, hi_nm);
  for (double x : b.breakpoints(lo_nm, hi_nm)) nodes.push_back(x);
  return gauss_legendre_pieces(std::move(nodes), lo_nm, hi_nm, [&](double x) { return a(x) * b(x); });
}

}  // namespace candela
