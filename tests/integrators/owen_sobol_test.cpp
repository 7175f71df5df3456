#include "integrators/owen_sobol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace candela::owen {
namespace {

// Scramble seeds for the tests: fixed, spread by a SplitMix64-style step.
std::vector<std::uint32_t> seeds(int count, std::uint64_t start) {
  std::vector<std::uint32_t> out;
  std::uint64_t x = start;
  for (int i = 0; i < count; ++i) {
    x += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    out.push_back(static_cast<std::uint32_t>(z ^ (z >> 31)));
  }
  return out;
}

// True when the points have exactly one in each of the 2^a x 2^b elementary boxes, for every a + b = k.
bool is_net(const std::vector<Point2>& points, int k) {
  for (int a = 0; a <= k; ++a) {
    const int b = k - a;
    std::vector<int> count(std::size_t{1} << k, 0);
    for (const Point2& p : points) {
      const std::uint32_t i = a == 0 ? 0 : p.x >> (32 - a), j = b == 0 ? 0 : p.y >> (32 - b);
      ++count[(static_cast<std::size_t>(i) << b) | j];
    }
    for (int c : count)
      if (c != 1) return false;
  }
  return true;
}

TEST(OwenSobol, ReverseBitsMirrorsTheWord) {
  EXPECT_EQ(reverse_bits(1u), 0x80000000u);
  EXPECT_EQ(reverse_bits(0x80000000u), 1u);
  EXPECT_EQ(reverse_bits(0x0000000fu), 0xf0000000u);
  EXPECT_EQ(reverse_bits(0x12345678u), 0x1e6a2c48u);
  for (std::uint32_t x : seeds(100, 1)) EXPECT_EQ(reverse_bits(reverse_bits(x)), x);
}

TEST(OwenSobol, PairReversalReversesEachHalfIntoTheOther) {
  for (std::uint32_t x : seeds(100, 2))
    for (std::uint32_t y : seeds(3, x)) {
      const std::uint64_t r = reverse_bits_pair((static_cast<std::uint64_t>(y) << 32) | x);
      EXPECT_EQ(static_cast<std::uint32_t>(r >> 32), reverse_bits(x));
      EXPECT_EQ(static_cast<std::uint32_t>(r), reverse_bits(y));
    }
}

// The 2-D point (its two reversals done as one) is the shuffled index's two dimensions, each scrambled alone.
TEST(OwenSobol, TwoDimensionalPointIsEachDimensionScrambled) {
  for (std::uint32_t n = 0; n < 300; ++n)
    for (std::uint32_t k : seeds(3, n + 7)) {
      const std::uint32_t shuffle = k, xs = k * 0x9e3779b9u + 1u, ys = k ^ 0x85ebca6bu;
      const Point2 p = scrambled_sobol_2d(n, shuffle, xs, ys);
      const std::uint32_t i = shuffle_index(n, shuffle);
      EXPECT_EQ(p.x, nested_uniform_scramble(sobol_dimension0(i), xs));
      EXPECT_EQ(p.y, nested_uniform_scramble(sobol_dimension1(i), ys));
      EXPECT_EQ(p.x, scrambled_sobol_1d(n, shuffle, xs));
    }
}

// Dimension 1 from the superset transform equals the direction-number recurrence of the polynomial x + 1
// (v_1 = 1/2, v_k = v_(k-1) xor v_(k-1)/2): x_i = xor of v_k over the set bits k of i.
TEST(OwenSobol, DimensionOneMatchesItsDirectionNumbers) {
  std::uint32_t v[32];
  v[0] = 0x80000000u;
  for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
  EXPECT_EQ(v[1], 0xc0000000u);  // 3/4
  EXPECT_EQ(v[2], 0xa0000000u);  // 5/8
  EXPECT_EQ(v[3], 0xf0000000u);  // 15/16
  std::vector<std::uint32_t> indices = seeds(2000, 2);
  for (std::uint32_t i = 0; i < 4096; ++i) indices.push_back(i);
  for (std::uint32_t i : indices) {
    std::uint32_t expected = 0;
    for (int k = 0; k < 32; ++k)
      if ((i >> k) & 1u) expected ^= v[k];
    ASSERT_EQ(sobol_dimension1(i), expected) << i;
  }
  // The first points: 0, 1/2, 3/4, 1/4, 5/8, 1/8, 3/8, 7/8.
  const double first[] = {0.0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875};
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(sobol_dimension1(i) * 0x1.0p-32, first[i]) << i;
}

// Unscrambled, every aligned block of 2^k indices of dimensions (0, 1) is a (0, k, 2)-net.
TEST(OwenSobol, UnscrambledBlocksAreNets) {
  for (int k = 1; k <= 10; ++k)
    for (std::uint32_t block : {0u, 1u, 7u, 1000u}) {
      std::vector<Point2> p;
      for (std::uint32_t n = 0; n < (1u << k); ++n) {
        const std::uint32_t i = (block << k) | n;
        p.push_back({sobol_dimension0(i), sobol_dimension1(i)});
      }
      EXPECT_TRUE(is_net(p, k)) << "k " << k << ", block " << block;
    }
}

// Scrambled and shuffled, the first 2^k points of every randomisation are a (0, k, 2)-net.
TEST(OwenSobol, ScrambledPrefixesAreNetsForEverySeed) {
  const auto s = seeds(3 * 6, 3);
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k <= 12; ++k) {
      std::vector<Point2> p;
      for (std::uint32_t n = 0; n < (1u << k); ++n) p.push_back(scrambled_sobol_2d(n, s[3 * r], s[3 * r + 1], s[3 * r + 2]));
      EXPECT_TRUE(is_net(p, k)) << "seed set " << r << ", k " << k;
    }
}

// Also every later aligned block of 2^k sample indices (as a progressive render's later passes see them).
TEST(OwenSobol, ScrambledLaterBlocksAreNets) {
  const auto s = seeds(3, 4);
  for (int k = 2; k <= 8; ++k)
    for (std::uint32_t block = 1; block < 5; ++block) {
      std::vector<Point2> p;
      for (std::uint32_t n = 0; n < (1u << k); ++n) p.push_back(scrambled_sobol_2d((block << k) | n, s[0], s[1], s[2]));
      EXPECT_TRUE(is_net(p, k)) << "k " << k << ", block " << block;
    }
}

// The scramble is a bijection: the 2^k values j / 2^k, scrambled, have distinct leading k digits (a permutation
// of the 2^k intervals), and over all 2^16 low words too.
TEST(OwenSobol, ScrambleIsABijectionPerDimension) {
  for (std::uint32_t seed : seeds(8, 5)) {
    for (int k = 1; k <= 16; ++k) {
      std::vector<bool> seen(std::size_t{1} << k, false);
      for (std::uint32_t j = 0; j < (1u << k); ++j) {
        const std::uint32_t out = nested_uniform_scramble(j << (32 - k), seed) >> (32 - k);
        ASSERT_FALSE(seen[out]) << "seed " << seed << ", k " << k << ", j " << j;
        seen[out] = true;
      }
    }
    // The full words: distinct scrambles of 2^16 distinct inputs spread over the whole range.
    std::vector<bool> seen(std::size_t{1} << 16, false);
    for (std::uint32_t j = 0; j < (1u << 16); ++j) {
      const std::uint32_t out = laine_karras_permutation(j, seed) & 0xffffu;  // low bits depend on low bits only
      ASSERT_FALSE(seen[out]) << "seed " << seed << ", j " << j;
      seen[out] = true;
    }
  }
}

// Nested: a digit of the result depends only on the digits before it and itself, so inputs that share their
// first d digits give outputs that share their first d digits; and the scramble is not the identity.
TEST(OwenSobol, ScrambleIsNested) {
  const auto s = seeds(4, 6);
  const auto xs = seeds(200, 7);
  int changed = 0;
  for (std::uint32_t seed : s)
    for (std::uint32_t x : xs)
      for (int d = 1; d < 32; ++d) {
        const std::uint32_t y = x ^ (1u << (31 - d));  // differs from digit d + 1 on
        const std::uint32_t mask = ~0u << (32 - d);
        ASSERT_EQ(nested_uniform_scramble(x, seed) & mask, nested_uniform_scramble(y, seed) & mask);
        changed += nested_uniform_scramble(x, seed) != x;
      }
  EXPECT_GT(changed, 4 * 200 * 31 * 9 / 10);
}

// The shuffle sends the indices [0, 2^k) to one aligned block of 2^k indices, each once.
TEST(OwenSobol, ShuffleIsAPermutationOfAnAlignedBlock) {
  for (std::uint32_t seed : seeds(6, 8))
    for (int k = 1; k <= 14; ++k) {
      std::vector<bool> seen(std::size_t{1} << k, false);
      const std::uint32_t high = shuffle_index(0, seed) >> k;
      for (std::uint32_t n = 0; n < (1u << k); ++n) {
        const std::uint32_t i = shuffle_index(n, seed);
        ASSERT_EQ(i >> k, high) << "seed " << seed << ", k " << k;
        ASSERT_FALSE(seen[i & ((1u << k) - 1)]);
        seen[i & ((1u << k) - 1)] = true;
      }
    }
}

// Unbiased, and far less variance than independent samples for a smooth integrand: the estimate of
// the integral of x y over [0,1)^2 (exactly 1/4) from N = 256 points, over R = 400 independent randomisations.
// Independent points have variance Var(xy) / N = (1/9 - 1/16) / 256 = 1.9e-4; scrambled nets of smooth
// integrands have O(N^-3) variance.
TEST(OwenSobol, ScrambledEstimatesAreUnbiasedWithLowVariance) {
  constexpr int R = 400, N = 256;
  const auto s = seeds(3 * R, 9);
  double sum = 0.0, sum2 = 0.0;
  for (int r = 0; r < R; ++r) {
    double e = 0.0;
    for (std::uint32_t n = 0; n < N; ++n) {
      const Point2 p = scrambled_sobol_2d(n, s[3 * r], s[3 * r + 1], s[3 * r + 2]);
      e += (p.x * 0x1.0p-32) * (p.y * 0x1.0p-32);
    }
    e /= N;
    sum += e, sum2 += e * e;
  }
  const double mean = sum / R, var = (sum2 - R * mean * mean) / (R - 1);
  const double sigma_mean = std::sqrt(var / R);
  EXPECT_LT(std::abs(mean - 0.25), 4.0 * sigma_mean + 1e-12) << mean;
  const double independent_var = (1.0 / 9.0 - 1.0 / 16.0) / N;
  EXPECT_LT(var, independent_var / 100.0) << var << " against " << independent_var;
  EXPECT_GT(var, 0.0);
}

// The 1-D sequence: the first 2^k points put one in each interval [j / 2^k, (j + 1) / 2^k).
TEST(OwenSobol, OneDimensionalPrefixesAreStratified) {
  const auto s = seeds(10, 10);
  for (int r = 0; r < 5; ++r)
    for (int k = 0; k <= 12; ++k) {
      std::vector<bool> seen(std::size_t{1} << k, false);
      for (std::uint32_t n = 0; n < (1u << k); ++n) {
        const std::uint32_t j = k == 0 ? 0 : scrambled_sobol_1d(n, s[2 * r], s[2 * r + 1]) >> (32 - k);
        ASSERT_FALSE(seen[j]) << "k " << k;
        seen[j] = true;
      }
    }
}

TEST(OwenSobol, UnitFloatIsBelowOne) {
  EXPECT_EQ(to_unit_float(0u), 0.0f);
  EXPECT_LT(to_unit_float(0xffffffffu), 1.0f);
  EXPECT_EQ(to_unit_float(0x80000000u), 0.5f);
}

}  // namespace
}  // namespace candela::owen
