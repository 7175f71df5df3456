#include "imaging/firefly_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace candela {
namespace {

TEST(imaging_FireflyStatistics, RatiosToTheMedian) {
  // 1..999 and one firefly of 1e6: median 500 (the 500th of 1000 values and the 501st, averaged: 500.5), the
  // 99.9th percentile by nearest rank is the 999th smallest value (999), the maximum 1e6.
  std::vector<double> y;
  for (int i = 1; i <= 999; ++i) y.push_back(i);
  y.push_back(1e6);
  const FireflyStatistics s = firefly_statistics(y);
  EXPECT_EQ(s.pixels, 1000u);
  EXPECT_EQ(s.non_finite, 0u);
  EXPECT_DOUBLE_EQ(s.median, 500.5);
  EXPECT_DOUBLE_EQ(s.p999, 999.0);
  EXPECT_DOUBLE_EQ(s.max, 1e6);
  ASSERT_TRUE(s.max_over_median && s.p999_over_median);
  EXPECT_DOUBLE_EQ(*s.max_over_median, 1e6 / 500.5);
  EXPECT_DOUBLE_EQ(*s.p999_over_median, 999.0 / 500.5);
  // Order does not matter; an odd count takes the middle value.
  const std::vector<double> odd{5.0, 1.0, 3.0};
  const FireflyStatistics o = firefly_statistics(odd);
  EXPECT_DOUBLE_EQ(o.median, 3.0);
  EXPECT_DOUBLE_EQ(o.p999, 5.0);  // ceil(0.999 * 3) = 3rd smallest
  EXPECT_DOUBLE_EQ(*o.max_over_median, 5.0 / 3.0);
}

TEST(imaging_FireflyStatistics, AUniformImageHasRatiosOfOne) {
  const std::vector<double> y(4096, 42.0);
  const FireflyStatistics s = firefly_statistics(y);
  EXPECT_DOUBLE_EQ(*s.max_over_median, 1.0);
  EXPECT_DOUBLE_EQ(*s.p999_over_median, 1.0);
}

TEST(imaging_FireflyStatistics, ZeroMedianIsNotDefinedNeverInfinite) {
  // Mostly black (a light seen against nothing): the ratios are not defined, not inf or NaN.
  std::vector<double> y(10, 0.0);
  y[3] = 7.0;
  const FireflyStatistics s = firefly_statistics(y);
  EXPECT_EQ(s.median, 0.0);
  EXPECT_DOUBLE_EQ(s.max, 7.0);
  EXPECT_FALSE(s.max_over_median);
  EXPECT_FALSE(s.p999_over_median);
  EXPECT_EQ(firefly_ratio_text(s.max_over_median), "not defined (median luminance 0)");
  EXPECT_EQ(firefly_ratio_text(2.5), "2.5");
  // No values at all.
  const FireflyStatistics e = firefly_statistics(std::vector<double>{});
  EXPECT_EQ(e.pixels, 0u);
  EXPECT_FALSE(e.max_over_median);
}

TEST(imaging_FireflyStatistics, NonFiniteValuesAreCountedAndLeftOut) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<double> y{1.0, nan, 2.0, inf, 3.0};
  const FireflyStatistics s = firefly_statistics(y);
  EXPECT_EQ(s.pixels, 3u);
  EXPECT_EQ(s.non_finite, 2u);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(*s.max_over_median, 1.5);
  EXPECT_TRUE(std::isfinite(*s.p999_over_median));
}

}  // namespace
}  // namespace candela
