#include "imaging/firefly_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace candela {

FireflyStatistics firefly_statistics(std::span<const double> luminance) {
  FireflyStatistics s;
  std::vector<double> v;
  v.reserve(luminance.size());
  for (const double y : luminance) {
    if (std::isfinite(y)) v.push_back(y);
    else ++s.non_finite;
  }
  s.pixels = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  // Nearest rank: the smallest value with at least 99.9 % of the values at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.999 * static_cast<double>(n)));
  s.p999 = v[std::clamp<std::size_t>(rank, 1, n) - 1];
  s.max = v.back();
  if (s.median > 0.0) {
    s.max_over_median = s.max / s.median;
    s.p999_over_median = s.p999 / s.median;
  }
  return s;
}

std::string firefly_ratio_text(const std::optional<double>& ratio) {
  if (!ratio) return "not defined (median luminance 0)";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", *ratio);
  return buffer;
}

}  // namespace candela
