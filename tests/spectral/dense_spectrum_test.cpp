#include "spectral/dense_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spectral/blackbody.h"
#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/line_spectrum.h"
#include "spectral/rgb_to_spectrum.h"
#include "spectral/tabulated_spectrum.h"
#include "spectral/wavelength_range.h"

namespace candela {
namespace {

// The largest |baked - exact| / (|exact| + floor) over a fine scan of the transported range
// (the bake is verified at the points where a smooth function's error peaks; the scan may
// find a little more between them, hence the factor 2 below).
double worst_relative_error(const DenseSpectrum& d, double floor) {
  double worst = 0.0;
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 0.0137) {
    const double exact = d.spectrum()(nm);
    worst = std::max(worst, std::abs(d(nm) - exact) / (std::abs(exact) + floor));
  }
  return worst;
}

// The largest error in units of what the bake promises: kDenseTolerance of the local value
// plus 1e-4 kDenseTolerance of the maximum.
double worst_error_in_tolerances(const DenseSpectrum& d) {
  return worst_relative_error(d, 1e-4 * d.spectrum().max_value()) / kDenseTolerance;
}

TEST(DenseSpectrum, ReproducesTablesOnTheGridToRounding) {
  // The Cornell box's layout: every 4 nm over 400-700, held outside (a reflectance).
  std::vector<double> values;
  for (int i = 0; i <= 75; ++i) values.push_back(0.3 + 0.4 * std::sin(0.37 * i) * std::sin(0.37 * i));
  const DenseSpectrum r(regular_tabulated_spectrum(400, 4, values, Extrapolation::clamp));
  EXPECT_TRUE(r.baked());
  EXPECT_EQ(r.step_nm(), 1.0);
  EXPECT_LT(worst_relative_error(r, 0.0), 1e-14);
  EXPECT_DOUBLE_EQ(r(360.0), values.front());
  EXPECT_DOUBLE_EQ(r(830.0), values.back());
  // The CIE tables (1 nm).
  for (const Spectrum* s : {&cie_x_bar(), &cie_y_bar(), &cie_z_bar()}) {
    const DenseSpectrum d(*s);
    EXPECT_TRUE(d.baked());
    EXPECT_LT(worst_relative_error(d, 1e-12), 1e-12);
  }
}

TEST(DenseSpectrum, EmissionTablesAreZeroOutsideAndExactAtTheirEnds) {
  const Spectrum s = tabulated_spectrum({400, 500, 600, 700}, {0.0, 8.0, 15.6, 18.4}) * 0.0221578;
  const DenseSpectrum d(s);
  EXPECT_TRUE(d.baked());
  EXPECT_EQ(d(700.0), s(700.0));
  EXPECT_EQ(d(400.0), s(400.0));
  EXPECT_EQ(d(700.001), 0.0);
  EXPECT_EQ(d(399.999), 0.0);
  EXPECT_EQ(d(360.0), 0.0);
  EXPECT_EQ(d(830.0), 0.0);
  EXPECT_LT(worst_relative_error(d, 1e-12 * s.max_value()), 1e-12);
}

TEST(DenseSpectrum, SmoothSpectraToBetterThanFloat) {
  for (double kelvin : {1000.0, 2856.0, 6504.0}) {
    const DenseSpectrum d(blackbody_spectrum(kelvin));
    EXPECT_TRUE(d.baked()) << kelvin;
    EXPECT_LT(worst_error_in_tolerances(d), 2.0) << kelvin;
  }
  const DenseSpectrum rgb(rgb_reflectance_spectrum({0.63, 0.065, 0.05}));
  EXPECT_TRUE(rgb.baked());
  EXPECT_LT(worst_error_in_tolerances(rgb), 2.0);
  const DenseSpectrum d65(*cie_illuminant("D65"));
  EXPECT_TRUE(d65.baked());
  EXPECT_LT(worst_error_in_tolerances(d65), 2.0);
}

TEST(DenseSpectrum, WhatNoGridReproducesStaysExact) {
  const DenseSpectrum line(line_spectrum(555.0, 0.05));
  EXPECT_FALSE(line.baked());
  const DenseSpectrum kink(tabulated_spectrum({400, 500.3, 700}, {0.1, 0.9, 0.2}, Extrapolation::clamp));
  EXPECT_FALSE(kink.baked());
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 0.31) {
    EXPECT_EQ(line(nm), line.spectrum()(nm));
    EXPECT_EQ(kink(nm), kink.spectrum()(nm));
  }
}

TEST(DenseSpectrum, SamplesAsTheExactSpectrumDoes) {
  const Spectrum s = normalized_blackbody_spectrum(3000.0) * 7.5;
  const DenseSpectrum d(s);
  EXPECT_EQ(DenseSpectrum()(555.0), 0.0);
  for (double u : {0.0, 0.13, 0.5, 0.77, 0.999}) {
    const auto lambda = SampledWavelengths::sample_visible(u);
    const SampledSpectrum a = d.sample(lambda), b = s.sample(lambda);
    for (int i = 0; i < SampledSpectrum::kSize; ++i) EXPECT_FLOAT_EQ(a[i], b[i]) << lambda[i];
  }
}

// sample() (vectorised where possible) returns what operator() does, lane by lane,
// inside and outside a bounded table.
TEST(DenseSpectrum, SampleIsTheLookupAtEachWavelength) {
  const DenseSpectrum emission(tabulated_spectrum({400, 500, 600, 700}, {0.0, 8.0, 15.6, 18.4}) * 0.0221578);
  const DenseSpectrum reflectance(
      regular_tabulated_spectrum(400, 4, std::vector<double>(76, 0.5), Extrapolation::clamp));
  const DenseSpectrum unbaked(line_spectrum(555.0, 0.05));
  for (const DenseSpectrum* d : {&emission, &reflectance, &unbaked}) {
    for (int k = 0; k < 1000; ++k) {
      const auto lambda = SampledWavelengths::sample_uniform(k / 1000.0);
      const SampledSpectrum s = d->sample(lambda);
      for (int i = 0; i < SampledSpectrum::kSize; ++i)
        EXPECT_EQ(s[i], static_cast<float>((*d)(lambda[i]))) << lambda[i];
    }
  }
}

}  // namespace
}  // namespace candela
