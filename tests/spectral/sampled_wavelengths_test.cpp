#include "spectral/sampled_wavelengths.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

// Simpson's rule on a fine grid, independent of the library's quadrature.
template <class F>
double simpson(F f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

TEST(WavelengthPdf, VisiblePdfIntegratesToOne) {
  EXPECT_NEAR(simpson(visible_wavelength_pdf, kLambdaMin, kLambdaMax), 1.0, 1e-10);
  EXPECT_EQ(visible_wavelength_pdf(kLambdaMin - 1.0), 0.0);
  EXPECT_EQ(visible_wavelength_pdf(kLambdaMax + 1.0), 0.0);
}

TEST(WavelengthPdf, UniformPdfIntegratesToOne) {
  const auto w = SampledWavelengths::sample_uniform(0.3);
  for (int i = 0; i < SampledWavelengths::kSize; ++i)
    EXPECT_NEAR(w.pdf(i) * (kLambdaMax - kLambdaMin), 1.0, 1e-6);
}

TEST(WavelengthPdf, VisibleSamplingInvertsTheCdf) {
  // The CDF of the pdf, integrated numerically, at the sampled wavelength must equal u.
  for (double u : {0.0, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 1.0}) {
    const double nm = sample_visible_wavelength(u);
    EXPECT_GE(nm, kLambdaMin);
    EXPECT_LE(nm, kLambdaMax);
    EXPECT_NEAR(simpson(visible_wavelength_pdf, kLambdaMin, nm), u, 1e-8) << "u = " << u;
  }
}

TEST(WavelengthPdf, VisibleConcentratesWhereVIsLarge) {
  // Luminance-weighted: the pdf is larger at 555 nm than at the ends of the range.
  EXPECT_GT(visible_wavelength_pdf(555.0), 5.0 * visible_wavelength_pdf(kLambdaMax));
  EXPECT_GT(visible_wavelength_pdf(555.0), 2.0 * visible_wavelength_pdf(kLambdaMin));
  EXPECT_GT(visible_wavelength_pdf(555.0), 1.0 / (kLambdaMax - kLambdaMin));
}

TEST(SampledWavelengths, HeroStratification) {
  const double u = 0.1;
  const auto w = SampledWavelengths::sample_uniform(u);
  const double spacing = (kLambdaMax - kLambdaMin) / SampledWavelengths::kSize;
  for (int i = 0; i < SampledWavelengths::kSize; ++i)
    EXPECT_NEAR(w[i], kLambdaMin + (u * (kLambdaMax - kLambdaMin)) + i * spacing, 1e-3);
  const auto wrapped = SampledWavelengths::sample_uniform(0.9);
  EXPECT_LT(wrapped[1], wrapped[0]);  // wrapped around the range
  const auto v = SampledWavelengths::sample_visible(0.4);
  for (int i = 0; i < SampledWavelengths::kSize; ++i) EXPECT_FLOAT_EQ(v.pdf(i), static_cast<float>(visible_wavelength_pdf(v[i])));
}

TEST(SampledWavelengths, TerminateSecondaryKeepsHero) {
  auto w = SampledWavelengths::sample_visible(0.3);
  const float hero_pdf = w.pdf(0);
  EXPECT_FALSE(w.secondary_terminated());
  w.terminate_secondary();
  EXPECT_TRUE(w.secondary_terminated());
  EXPECT_FLOAT_EQ(w.pdf(0), hero_pdf / SampledWavelengths::kSize);
  for (int i = 1; i < SampledWavelengths::kSize; ++i) EXPECT_EQ(w.pdf(i), 0.0f);
  w.terminate_secondary();  // idempotent
  EXPECT_FLOAT_EQ(w.pdf(0), hero_pdf / SampledWavelengths::kSize);
}

}  // namespace
}  // namespace candela
