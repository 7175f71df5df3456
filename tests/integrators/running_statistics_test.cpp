#include "integrators/running_statistics.h"

#include <gtest/gtest.h>

#include "support/test_random.h"

namespace candela {
namespace {

TEST(RunningStatistics, MeanVarianceAndMerge) {
  RunningStatistics a, b, all;
  test::TestRandom rng(4);
  for (int i = 0; i < 10000; ++i) {
    const double x = rng.uniform();
    (i % 3 ? a : b).add(x);
    all.add(x);
  }
  a.merge(b);
  EXPECT_EQ(a.count(), 10000u);
  EXPECT_NEAR(a.mean(), all.mean(), 1e-14);
  EXPECT_NEAR(a.variance(), all.variance(), 1e-12);
  EXPECT_NEAR(all.variance(), 1.0 / 12.0, 4e-3);  // uniform on [0, 1)
}

TEST(RunningStatistics, NoPrecisionLossOnALargeOffset) {
  // 1e8 samples of 1e8 + {0.1 or 0.3}: a naive float or double sum of squares loses the variance entirely.
  RunningStatistics s;
  for (int i = 0; i < 100000000; ++i) s.add(1e8 + (i % 2 ? 0.3 : 0.1));
  EXPECT_NEAR(s.mean() - 1e8, 0.2, 1e-6);
  EXPECT_NEAR(s.variance(), 0.01, 1e-6);
  EXPECT_NEAR(s.sum() - 1e16, 2e7, 1.0);  // compensated: exact to the spacing of doubles near 1e16 (2)
}

}  // namespace
}  // namespace candela
