#pragma once
// Firefly statistics of a rendered image: how far its brightest pixels stand
// above its typical pixel, as ratios to the median pixel luminance. A path
// tracer's rare, very bright samples ("fireflies") raise the maximum and the
// top percentile long before they move the median, so these two ratios make a
// regression in an estimator's tail visible at a glance.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace candela {

struct FireflyStatistics {
  std::uint64_t pixels = 0;      // finite values the statistics are over
  std::uint64_t non_finite = 0;  // NaN or infinite values, left out (and counted)
  double median = 0.0;           // median luminance (mean of the two middle values for an even count)
  double p999 = 0.0;             // the 99.9th percentile (nearest rank: the ceil(0.999 n)-th smallest value)
  double max = 0.0;              // largest luminance
  // max / median and p999 / median; nullopt (not defined) when the median is 0
  // (more than half the pixels are black) or there are no finite values.
  std::optional<double> max_over_median;
  std::optional<double> p999_over_median;
};

// The statistics of a luminance array (cd/m^2, any order). Pure function.
FireflyStatistics firefly_statistics(std::span<const double> luminance);

// "123.4" for a defined ratio, "not defined (median luminance 0)" otherwise:
// the text written to EXR attributes and printed (never inf or NaN).
std::string firefly_ratio_text(const std::optional<double>& ratio);

}  // namespace candela
