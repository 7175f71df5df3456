#include "spectral/rgb_to_spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/colorimetry.h"
#include "spectral/rgb_color_space.h"

namespace candela {
namespace {

const Spectrum& d65() {
  static const Spectrum s = *cie_illuminant("D65");
  return s;
}

// The colour of a reflectance under D65, in linear sRGB: what the fit matches.
Rgb colour_of(const Spectrum& reflectance) { return linear_srgb().from_xyz(reflectance_to_xyz(reflectance, d65())); }

double max_abs_error(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

std::string str(const Rgb& c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

// Every (r, g, b) in {0, 1/16, ..., 1}^3: the whole cube, faces, edges and corners included.
constexpr int kSteps = 16;

struct GridFit {
  Rgb rgb;
  Spectrum spectrum;
};

// The grid's spectra, fitted once for the tests below (and timed).
const std::vector<GridFit>& grid_fits() {
  static const std::vector<GridFit> fits = [] {
    std::vector<GridFit> out;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; j <= kSteps; ++j)
        for (int k = 0; k <= kSteps; ++k) {
          const Rgb rgb{double(i) / kSteps, double(j) / kSteps, double(k) / kSteps};
          out.push_back({rgb, rgb_reflectance_spectrum(rgb)});
        }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[ timing ] fitted " << out.size() << " colours in " << seconds * 1e3 << " ms ("
              << seconds * 1e6 / double(out.size()) << " us per colour)\n";
    return out;
  }();
  return fits;
}

TEST(SrgbToSpectrum, RoundTripsTheWholeSrgbCube) {
  const auto& fits = grid_fits();
  ASSERT_EQ(fits.size(), std::size_t((kSteps + 1) * (kSteps + 1) * (kSteps + 1)));
  // Greys are constant spectra by design, so their error is the offset of
  // the tabulated D65's white from sRGB's (~4e-4 at white); the others are
  // fitted to 1e-7.
  double worst = 0.0, worst_non_grey = 0.0;
  Rgb worst_rgb, worst_non_grey_rgb;
  for (const auto& f : fits) {
    const double e = max_abs_error(colour_of(f.spectrum), f.rgb);
    EXPECT_LT(e, 1e-3) << "rgb " << str(f.rgb);
    if (e > worst) worst = e, worst_rgb = f.rgb;
    const bool grey = f.rgb.r == f.rgb.g && f.rgb.g == f.rgb.b;
    if (!grey && e > worst_non_grey) worst_non_grey = e, worst_non_grey_rgb = f.rgb;
  }
  std::cout << "[ result ] max round-trip error " << worst << " at rgb " << str(worst_rgb)
            << "; over non-greys " << worst_non_grey << " at rgb " << str(worst_non_grey_rgb) << "\n";
  EXPECT_LT(worst_non_grey, 1e-6);
}

TEST(SrgbToSpectrum, ReflectancesStayInTheUnitInterval) {
  for (const auto& f : grid_fits()) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < 1000; ++i) {
      const double v = f.spectrum(kCieMinNm + (kCieMaxNm - kCieMinNm) * i / 999.0);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    EXPECT_GE(lo, 0.0) << "rgb " << str(f.rgb);
    EXPECT_LE(hi, 1.0) << "rgb " << str(f.rgb);
    EXPECT_LE(hi, f.spectrum.max_value() * (1 + 1e-12)) << "rgb " << str(f.rgb);
    EXPECT_LE(f.spectrum.max_value(), 1.0) << "rgb " << str(f.rgb);
  }
}

TEST(SrgbToSpectrum, GreysAreConstant) {
  for (int i = 0; i <= kSteps; ++i) {
    const double v = double(i) / kSteps;
    const SigmoidPolynomial p = fit_sigmoid_polynomial({v, v, v});
    EXPECT_EQ(p.c0, 0.0);
    EXPECT_EQ(p.c1, 0.0);
    const Spectrum s = rgb_reflectance_spectrum({v, v, v});
    for (double nm = 300.0; nm <= 900.0; nm += 10.0) EXPECT_NEAR(s(nm), v, 1e-15) << v << " at " << nm << " nm";
  }
  const Spectrum white = rgb_reflectance_spectrum({1, 1, 1}), black = rgb_reflectance_spectrum({0, 0, 0});
  for (double nm = 300.0; nm <= 900.0; nm += 10.0) {
    EXPECT_EQ(white(nm), 1.0);
    EXPECT_EQ(black(nm), 0.0);
  }
  EXPECT_EQ(white.max_value(), 1.0);
  EXPECT_EQ(black.max_value(), 0.0);
}

TEST(SrgbToSpectrum, SigmoidPolynomialEvaluatesTheModel) {
  const SigmoidPolynomial p{-3.0, 2.0, 1.0};
  for (double nm : {360.0, 500.0, 595.0, 700.0, 830.0}) {
    const double t = (nm - kSigmoidCentreNm) / kSigmoidHalfWidthNm;
    const double x = -3.0 * t * t + 2.0 * t + 1.0;
    EXPECT_NEAR(p(nm), 0.5 + x / (2.0 * std::sqrt(1.0 + x * x)), 1e-15) << nm;
  }
  EXPECT_EQ(p(300.0), p(360.0));  // held outside the CIE range
  EXPECT_EQ(p(900.0), p(830.0));
  // The vertex t = 1/3 is the maximum: x = 4/3.
  EXPECT_NEAR(p.max_value(), 0.5 + (4.0 / 3.0) / (2.0 * std::sqrt(1.0 + 16.0 / 9.0)), 1e-15);
}

TEST(SrgbToSpectrum, FitsSaturatedColoursToTheTolerance) {
  // A few named colours, checked through the solver's own output.
  for (const Rgb rgb : {Rgb{0.63, 0.065, 0.05}, Rgb{1, 0, 0}, Rgb{0, 1, 0}, Rgb{0, 0, 1}, Rgb{1, 1, 0},
                        Rgb{0, 1, 1}, Rgb{1, 0, 1}, Rgb{1, 1, 0.9375}, Rgb{0.0625, 0, 0}}) {
    const SigmoidPolynomial p = fit_sigmoid_polynomial(rgb);
    const Spectrum s = rgb_reflectance_spectrum(rgb);
    EXPECT_LT(max_abs_error(colour_of(s), rgb), 1e-3) << str(rgb) << " c = " << p.c0 << ", " << p.c1 << ", " << p.c2;
    EXPECT_EQ(s(550.0), p(550.0));
  }
}

TEST(SrgbToSpectrum, ColoursBeyondTheModelGetTheClosestFit) {
  // The constant 1 comes out slightly off white (the tabulated D65's white
  // point is not exactly sRGB's), so within ~4e-4 of white no reflectance
  // <= 1 matches; the fit gives up quickly with the nearest it finds.
  const Rgb white = colour_of(constant_spectrum(1.0));
  EXPECT_GT(max_abs_error(white, {1, 1, 1}), 1e-4) << str(white);
  EXPECT_LT(max_abs_error(white, {1, 1, 1}), 5e-4) << str(white);
  for (const Rgb rgb : {Rgb{1, 1, 0.9999}, Rgb{0.9999, 1, 1}, Rgb{1, 0.9999, 1}}) {
    const Spectrum s = rgb_reflectance_spectrum(rgb);
    EXPECT_LT(max_abs_error(colour_of(s), rgb), 5e-4) << str(rgb);
    EXPECT_LE(s.max_value(), 1.0) << str(rgb);
  }
}

TEST(SrgbToSpectrum, DescribesItsOrigin) {
  EXPECT_EQ(rgb_reflectance_spectrum({0.63, 0.065, 0.05}).describe(), "rgb(0.63, 0.065, 0.05) upsampled (Jakob-Hanika 2019)");
  EXPECT_NE(rgb_unbounded_spectrum({2, 1, 0.5}).describe().find("rgb(2, 1, 0.5)"), std::string::npos);
  EXPECT_NE(rgb_illuminant_spectrum({2, 1, 0.5}).describe().find("Jakob-Hanika 2019"), std::string::npos);
}

TEST(SrgbToSpectrum, UnboundedRoundTrips) {
  for (const Rgb rgb : {Rgb{2, 1, 0.5}, Rgb{10, 0, 0}, Rgb{0.2, 0.3, 0.1}, Rgb{3, 3, 3}}) {
    const Spectrum s = rgb_unbounded_spectrum(rgb);
    const Rgb back = colour_of(s);
    const double m = rgb.max_component();
    EXPECT_LT(max_abs_error(back, rgb) / m, 1e-3) << str(rgb) << " -> " << str(back);
    EXPECT_LE(s.max_value(), 2.0 * m);
  }
  const Spectrum grey = rgb_unbounded_spectrum({3, 3, 3});
  for (double nm = 360.0; nm <= 830.0; nm += 10.0) EXPECT_EQ(grey(nm), 3.0);
  const Spectrum black = rgb_unbounded_spectrum({0, 0, 0});
  for (double nm = 360.0; nm <= 830.0; nm += 10.0) EXPECT_EQ(black(nm), 0.0);
}

TEST(SrgbToSpectrum, IlluminantOfWhiteIsD65) {
  const Spectrum s = rgb_illuminant_spectrum({1, 1, 1});
  const double ratio = s(560.0) / d65()(560.0);
  ASSERT_GT(ratio, 0.0);
  for (double nm = 380.0; nm <= 780.0; nm += 1.0) EXPECT_NEAR(s(nm) / d65()(nm), ratio, 1e-6 * ratio) << nm;
  // The documented scale: the emission's XYZ is linear sRGB's XYZ of the rgb.
  for (const Rgb rgb : {Rgb{1, 1, 1}, Rgb{2, 1, 0.5}}) {
    const Xyz want = linear_srgb().to_xyz(rgb), got = spectrum_to_xyz(rgb_illuminant_spectrum(rgb));
    EXPECT_NEAR(got.y, want.y, 1e-3 * want.y) << str(rgb);
    EXPECT_LT(max_abs_error(linear_srgb().from_xyz(got), rgb), 1e-3 * rgb.max_component()) << str(rgb);
  }
  EXPECT_EQ(s(200.0), 0.0);  // D65's table starts at 300 nm
}

TEST(SrgbToSpectrum, RejectsInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const Rgb rgb : {Rgb{-0.1, 0, 0}, Rgb{0, 1.5, 0}, Rgb{0, 0, nan}, Rgb{inf, 0, 0}}) {
    EXPECT_THROW(rgb_reflectance_spectrum(rgb), std::invalid_argument) << str(rgb);
    EXPECT_THROW(fit_sigmoid_polynomial(rgb), std::invalid_argument) << str(rgb);
  }
  for (const Rgb rgb : {Rgb{-0.1, 0, 0}, Rgb{0, nan, 0}, Rgb{0, 0, inf}}) {
    EXPECT_THROW(rgb_unbounded_spectrum(rgb), std::invalid_argument) << str(rgb);
    EXPECT_THROW(rgb_illuminant_spectrum(rgb), std::invalid_argument) << str(rgb);
  }
  try {
    rgb_reflectance_spectrum({0.5, 1.25, 0.5});
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("component g"), std::string::npos) << what;
    EXPECT_NE(what.find("1.25"), std::string::npos) << what;
    EXPECT_NE(what.find("[0, 1]"), std::string::npos) << what;
  }
  try {
    rgb_unbounded_spectrum({0.5, 0.5, -2});
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("component b"), std::string::npos) << what;
    EXPECT_NE(what.find(">= 0"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace candela
