// The film's two ways in: independent per-pixel estimates (paths, passes) and
// splats from any thread onto any pixel, normalised by the splat scale.

#include "integrators/film.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace candela {
namespace {

TEST(Film, SplatsFromManyThreadsAddUpToTheSameValueAsASample) {
  const SampledWavelengths lambda = SampledWavelengths::sample_uniform(0.3, 400.0, 700.0);
  const SampledSpectrum radiance(std::array<float, 4>{0.5f, 1.0f, 2.0f, 0.25f});
  const auto bins = SpectralBinning::parse("400:700:10");
  Film reference(4, 2, bins), splatted(4, 2, bins);
  reference.add_sample(3, 1, radiance, lambda);
  EXPECT_FALSE(splatted.has_splats());
  // 2 threads x 50000 splats of the same radiance onto one pixel, normalised by 1 / 100000.
  constexpr int kPerThread = 50000;
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < kPerThread; ++i) splatted.add_splat(3, 1, radiance, lambda);
    });
  for (auto& t : threads) t.join();
  splatted.set_splat_scale(1.0 / (2.0 * kPerThread));
  EXPECT_TRUE(splatted.has_splats());
  double a[3], b[3];
  reference.xyz(3, 1, a);
  splatted.xyz(3, 1, b);
  ASSERT_GT(a[1], 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], a[c], 1e-9 * a[c]) << c;  // no splat lost to a race
  for (std::size_t k = 0; k < bins.bin_count(); ++k) EXPECT_NEAR(splatted.spectral(3, 1, k), reference.spectral(3, 1, k), 1e-9);
  splatted.xyz(0, 0, b);
  EXPECT_EQ(b[1], 0.0);  // other pixels untouched
  // Samples and splats add: the pixel's value is the mean of its samples plus the scaled splats.
  splatted.add_sample(3, 1, radiance, lambda);
  splatted.xyz(3, 1, b);
  EXPECT_NEAR(b[1], 2.0 * a[1], 1e-9 * a[1]);
}

}  // namespace
}  // namespace candela
