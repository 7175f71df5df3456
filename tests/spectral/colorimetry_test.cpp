#include "spectral/colorimetry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spectral/blackbody.h"
#include "spectral/cct.h"
#include "spectral/cie_data.h"
#include "spectral/cie_illuminants.h"
#include "spectral/rgb_color_space.h"
#include "support/test_random.h"

namespace candela {
namespace {

Chromaticity xy_of(const char* illuminant) { return chromaticity(spectrum_to_xyz(*cie_illuminant(illuminant))); }

TEST(Chromaticity, StandardIlluminants) {
  const auto d65 = xy_of("D65");
  EXPECT_NEAR(d65.x, 0.3127, 2e-4);
  EXPECT_NEAR(d65.y, 0.3290, 2e-4);
  const auto a = xy_of("A");
  EXPECT_NEAR(a.x, 0.4476, 2e-4);
  EXPECT_NEAR(a.y, 0.4074, 2e-4);
  const auto e = xy_of("E");
  EXPECT_NEAR(e.x, 1.0 / 3.0, 2e-4);
  EXPECT_NEAR(e.y, 1.0 / 3.0, 2e-4);
}

// An independent computation: Planck's law in long double summed with the
// 5 nm trapezoid rule directly on the raw CMF table.
Chromaticity reference_blackbody_xy(long double kelvin) {
  const long double h = 6.62607015e-34L, c = 299792458.0L, k = 1.380649e-23L;
  const auto& xt = cie_data::cie1931_x();
  const auto& yt = cie_data::cie1931_y();
  const auto& zt = cie_data::cie1931_z();
  long double x = 0, y = 0, z = 0;
  for (std::size_t i = 0; i < xt.size; ++i) {
    const long double l = (xt.start_nm + 5.0L * i) * 1e-9L;
    const long double p = 1.0L / (l * l * l * l * l * std::expm1(h * c / (l * k * kelvin)));
    const long double w = (i == 0 || i + 1 == xt.size) ? 0.5L : 1.0L;
    x += w * p * xt.values[i], y += w * p * yt.values[i], z += w * p * zt.values[i];
  }
  return {static_cast<double>(x / (x + y + z)), static_cast<double>(y / (x + y + z))};
}

TEST(Chromaticity, BlackbodiesAgainstAnIndependentComputation) {
  for (double t : {2856.0, 6500.0}) {
    const auto ours = chromaticity(spectrum_to_xyz(blackbody_spectrum(t)));
    const auto ref = reference_blackbody_xy(t);
    EXPECT_NEAR(ours.x, ref.x, 2e-4) << t;
    EXPECT_NEAR(ours.y, ref.y, 2e-4) << t;
  }
  // The Planckian locus published by the CIE (15:2004) at 2856 K is illuminant A's point.
  const auto p2856 = chromaticity(spectrum_to_xyz(blackbody_spectrum(2856.0)));
  EXPECT_NEAR(p2856.x, 0.4476, 3e-4);
  EXPECT_NEAR(p2856.y, 0.4074, 3e-4);
}

TEST(CorrelatedColourTemperature, StandardIlluminants) {
  const auto d65 = correlated_colour_temperature(xy_of("D65"));
  ASSERT_TRUE(d65.valid);
  EXPECT_NEAR(d65.kelvin, 6504.0, 5.0);
  EXPECT_NEAR(d65.duv, 0.0032, 0.0005);  // D65 lies above the locus
  const auto a = correlated_colour_temperature(xy_of("A"));
  ASSERT_TRUE(a.valid);
  EXPECT_NEAR(a.kelvin, 2856.0, 5.0);
  EXPECT_NEAR(a.duv, 0.0, 1e-5);
}

TEST(CorrelatedColourTemperature, RecoversBlackbodyTemperatures) {
  for (double t : {1000.0, 1500.0, 2700.0, 4000.0, 6500.0, 10000.0, 25000.0}) {
    const auto r = correlated_colour_temperature(planckian_chromaticity(t));
    ASSERT_TRUE(r.valid) << t;
    EXPECT_NEAR(r.kelvin / t, 1.0, 1e-5) << t;
    EXPECT_NEAR(r.duv, 0.0, 1e-7);
  }
  // Far from the locus (a saturated green) there is no meaningful CCT.
  EXPECT_FALSE(correlated_colour_temperature({0.2, 0.7}).valid);
}

TEST(RgbColorSpace, WhiteAndPrimaries) {
  const auto& s = linear_srgb();
  const Xyz white = s.to_xyz({1, 1, 1});
  const auto w = chromaticity(white);
  EXPECT_NEAR(white.y, 1.0, 1e-12);
  EXPECT_NEAR(w.x, 0.3127, 1e-12);
  EXPECT_NEAR(w.y, 0.3290, 1e-12);
  const auto red = chromaticity(s.to_xyz({1, 0, 0}));
  EXPECT_NEAR(red.x, 0.64, 1e-12);
  EXPECT_NEAR(red.y, 0.33, 1e-12);
  // The luminance row of BT.709 is Y = 0.2126 R + 0.7152 G + 0.0722 B (to its 4 published digits).
  EXPECT_NEAR(s.rgb_to_xyz_matrix().m[1][0], 0.2126, 5e-5);
  EXPECT_NEAR(s.rgb_to_xyz_matrix().m[1][1], 0.7152, 5e-5);
  EXPECT_NEAR(s.rgb_to_xyz_matrix().m[1][2], 0.0722, 5e-5);
  const Rgb back = s.from_xyz(s.to_xyz({0.2, 0.5, 0.9}));
  EXPECT_NEAR(back.r, 0.2, 1e-12);
  EXPECT_NEAR(back.g, 0.5, 1e-12);
  EXPECT_NEAR(back.b, 0.9, 1e-12);
}

// The Monte Carlo XYZ estimator converges to the exact quadrature for every
// wavelength strategy: |mean - exact| < 4 standard errors at a fixed seed.
void check_estimator(const Spectrum& s, WavelengthStrategy strategy, std::uint64_t seed) {
  const Xyz exact = spectrum_to_xyz(s);
  test::TestRandom rng(seed);
  test::MeanEstimator ex, ey, ez;
  for (int i = 0; i < 200000; ++i) {
    const auto lambda = SampledWavelengths::sample(strategy, rng.uniform());
    const Xyz e = estimate_xyz(s.sample(lambda), lambda);
    ex.add(e.x), ey.add(e.y), ez.add(e.z);
  }
  EXPECT_LT(std::abs(ex.mean() - exact.x), 4 * ex.standard_error()) << s.describe();
  EXPECT_LT(std::abs(ey.mean() - exact.y), 4 * ey.standard_error()) << s.describe();
  EXPECT_LT(std::abs(ez.mean() - exact.z), 4 * ez.standard_error()) << s.describe();
  // And the error bar itself is small: the estimator is useful, not just unbiased.
  EXPECT_LT(ey.standard_error(), 5e-3 * exact.y) << s.describe();
}

TEST(XyzEstimator, ConvergesForEveryStrategy) {
  for (auto strategy : {WavelengthStrategy::uniform, WavelengthStrategy::visible}) {
    check_estimator(*cie_illuminant("D65"), strategy, 1);
    check_estimator(*cie_illuminant("F11"), strategy, 2);
    check_estimator(normalized_blackbody_spectrum(2856.0), strategy, 3);
  }
}

TEST(XyzEstimator, HeroOnlyAfterTermination) {
  const auto s = *cie_illuminant("D65");
  const Xyz exact = spectrum_to_xyz(s);
  test::TestRandom rng(7);
  test::MeanEstimator ey;
  for (int i = 0; i < 200000; ++i) {
    auto lambda = SampledWavelengths::sample_visible(rng.uniform());
    lambda.terminate_secondary();
    ey.add(estimate_xyz(s.sample(lambda), lambda).y);
  }
  EXPECT_LT(std::abs(ey.mean() - exact.y), 4 * ey.standard_error());
}

}  // namespace
}  // namespace candela
