#include "spectral/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spectral/cie_illuminants.h"
#include "spectral/line_spectrum.h"
#include "spectral/spectral_integration.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

TEST(TabulatedSpectrum, InterpolatesLinearly) {
  const auto s = tabulated_spectrum({400, 500, 600}, {0.0, 1.0, 0.5});
  EXPECT_DOUBLE_EQ(s(450), 0.5);
  EXPECT_DOUBLE_EQ(s(550), 0.75);
  EXPECT_DOUBLE_EQ(s(600), 0.5);
  EXPECT_DOUBLE_EQ(s(399), 0.0);
  EXPECT_DOUBLE_EQ(s(601), 0.0);
  const auto c = tabulated_spectrum({400, 500}, {0.2, 0.4}, Extrapolation::clamp);
  EXPECT_DOUBLE_EQ(c(300), 0.2);
  EXPECT_DOUBLE_EQ(c(900), 0.4);
  EXPECT_DOUBLE_EQ(s.max_value(), 1.0);
}

TEST(TabulatedSpectrum, ValidatesItsInput) {
  EXPECT_THROW(tabulated_spectrum({400, 500}, {1.0}), std::invalid_argument);
  EXPECT_THROW(tabulated_spectrum({400}, {1.0}), std::invalid_argument);
  EXPECT_THROW(tabulated_spectrum({500, 400}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(tabulated_spectrum({400, 400}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(tabulated_spectrum({400, 500}, {1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(tabulated_spectrum({400, 500}, {1.0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(tabulated_spectrum({400, INFINITY}, {1.0, 1.0}), std::invalid_argument);
  try {
    tabulated_spectrum({400, 500, 450}, {1, 1, 1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("450"), std::string::npos) << e.what();
  }
}

TEST(SpectralIntegration, ExactForPiecewiseLinearProducts) {
  // (x - 400) on [400, 500] times the constant 2: integral 2 * 100^2 / 2 = 10000.
  const auto ramp = tabulated_spectrum({400, 500}, {0, 100});
  EXPECT_NEAR(integrate_product(ramp, constant_spectrum(2.0), 400, 500), 10000.0, 1e-9);
  // ramp^2: integral of t^2 over [0, 100] = 1e6 / 3 (quadratic: Gauss-Legendre is exact).
  EXPECT_NEAR(integrate_product(ramp, ramp, 400, 500), 1e6 / 3.0, 1e-6);
  // Breakpoints of both factors that do not coincide.
  const auto a = tabulated_spectrum({400, 433.3, 500}, {1, 3, 1});
  const auto b = tabulated_spectrum({400, 471.7, 500}, {2, 0, 2});
  const double h = 0.01;  // reference by a fine trapezoid sum on both grids' union
  double ref = 0.0;
  for (double x = 400; x < 500 - 1e-9; x += h) ref += 0.5 * h * (a(x) * b(x) + a(x + h) * b(x + h));
  EXPECT_NEAR(integrate_product(a, b, 400, 500), ref, 1e-3);
}

TEST(LineSpectrum, HasUnitIntegralAndGivenWidth) {
  for (double fwhm : {0.01, 1.0, 20.0}) {
    const auto l = line_spectrum(555.0, fwhm);
    EXPECT_NEAR(integrate(l, 555 - 50 * fwhm, 555 + 50 * fwhm), 1.0, 1e-9) << fwhm;
    EXPECT_NEAR(l(555 + fwhm / 2) / l(555), 0.5, 1e-12);
  }
  EXPECT_THROW(line_spectrum(555.0, 0.0), std::invalid_argument);
  EXPECT_THROW(line_spectrum(-1.0, 1.0), std::invalid_argument);
}

TEST(SpectrumArithmetic, SumsProductsAndScales) {
  const auto a = constant_spectrum(2.0), b = tabulated_spectrum({400, 600}, {1, 3});
  EXPECT_DOUBLE_EQ((a + b)(500), 4.0);
  EXPECT_DOUBLE_EQ((a * b)(500), 4.0);
  EXPECT_DOUBLE_EQ((b * 0.5)(600), 1.5);
  EXPECT_DOUBLE_EQ((0.5 * b)(400), 0.5);
  EXPECT_DOUBLE_EQ(Spectrum()(500), 0.0);
  const auto w = SampledWavelengths::sample_uniform(0.2, 400, 600);
  const SampledSpectrum s = b.sample(w);
  for (int i = 0; i < SampledSpectrum::kSize; ++i) EXPECT_FLOAT_EQ(s[i], static_cast<float>(b(w[i])));
}

TEST(SampledSpectrumOps, SafeDivisionAndReductions) {
  SampledSpectrum a(std::array<float, 4>{1, 2, 3, 4}), b(std::array<float, 4>{2, 0, 1, 4});
  const auto q = safe_div(a, b);
  EXPECT_FLOAT_EQ(q[0], 0.5f);
  EXPECT_FLOAT_EQ(q[1], 0.0f);
  EXPECT_FLOAT_EQ(a.average(), 2.5f);
  EXPECT_FLOAT_EQ(a.max_value(), 4.0f);
  EXPECT_FLOAT_EQ(b.min_value(), 0.0f);
  EXPECT_TRUE(SampledSpectrum().is_black());
  EXPECT_FALSE(a.is_black());
}

TEST(CieIlluminants, AllStandardNamesExist) {
  for (const char* n : {"A", "D50", "D65", "E", "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12"})
    EXPECT_TRUE(cie_illuminant(n).has_value()) << n;
  EXPECT_FALSE(cie_illuminant("D66").has_value());
  EXPECT_DOUBLE_EQ((*cie_illuminant("E"))(1234.0), 1.0);
}

}  // namespace
}  // namespace candela
