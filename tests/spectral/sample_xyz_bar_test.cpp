#include <gtest/gtest.h>

#include "spectral/cie_observer.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {
namespace {

// sample_xyz_bar uses its own interleaved table; it must agree with the tabulated spectra.
TEST(SampleXyzBar, AgreesWithTheMatchingFunctions) {
  for (int k = 0; k <= 1000; ++k) {
    const double u = k / 1000.0 * 0.999999;
    for (const auto& lambda : {SampledWavelengths::sample_visible(u), SampledWavelengths::sample_uniform(u)}) {
      const SampledXyzBar bar = sample_xyz_bar(lambda);
      const SampledSpectrum x = cie_x_bar().sample(lambda), y = cie_y_bar().sample(lambda);
      const SampledSpectrum z = cie_z_bar().sample(lambda);
      for (int i = 0; i < SampledSpectrum::kSize; ++i) {
        EXPECT_FLOAT_EQ(bar.x[i], x[i]) << lambda[i];
        EXPECT_FLOAT_EQ(bar.y[i], y[i]) << lambda[i];
        EXPECT_FLOAT_EQ(bar.z[i], z[i]) << lambda[i];
      }
    }
  }
  // The first node of the tables (u = 0: the hero wavelength is kLambdaMin).
  const SampledWavelengths first = SampledWavelengths::sample_uniform(0.0);
  ASSERT_EQ(first[0], static_cast<float>(kLambdaMin));
  EXPECT_EQ(sample_xyz_bar(first).x[0], cie_x_bar().sample(first)[0]);
}

}  // namespace
}  // namespace candela
