#include "spectral/blackbody.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "spectral/physical_constants.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

// Planck's law in long double, written directly from the formula, as an independent check.
long double planck_reference(long double nm, long double kelvin) {
  const long double h = 6.62607015e-34L, c = 299792458.0L, k = 1.380649e-23L;
  const long double l = nm * 1e-9L;
  return 2.0L * h * c * c / (l * l * l * l * l) / std::expm1(h * c / (l * k * kelvin)) * 1e-9L;
}

TEST(Blackbody, MatchesPlanckFormula) {
  for (double t : {300.0, 1000.0, 2856.0, 6500.0, 20000.0})
    for (double nm : {200.0, 380.0, 555.0, 780.0, 2000.0, 10000.0})
      EXPECT_NEAR(planck_radiance(nm, t) / static_cast<double>(planck_reference(nm, t)), 1.0, 1e-12)
          << t << " K, " << nm << " nm";
}

TEST(Blackbody, WienDisplacementLaw) {
  for (double t : {1000.0, 2856.0, 5778.0, 6500.0, 10000.0}) {
    const double peak = wien_peak_nm(t);
    EXPECT_NEAR(peak * t, 2.897771955e6, 1e-2);  // b = 2.897771955e-3 m K (CODATA)
    // The radiance is lower on both sides of the peak, and the numerical derivative vanishes there.
    const double d = peak * 1e-4;
    EXPECT_GT(planck_radiance(peak, t), planck_radiance(peak - d, t));
    EXPECT_GT(planck_radiance(peak, t), planck_radiance(peak + d, t));
    const double slope = (planck_radiance(peak + d, t) - planck_radiance(peak - d, t)) / (2 * d);
    EXPECT_LT(std::abs(slope) * peak / planck_radiance(peak, t), 1e-6);
  }
}

TEST(Blackbody, StefanBoltzmannTotal) {
  EXPECT_NEAR(kStefanBoltzmann, 5.670374419e-8, 1e-16);  // CODATA 2018
  for (double t : {1000.0, 2856.0, 6500.0}) {
    // Integrate over 0.05*peak .. 400*peak, where all but ~1e-9 of the power lies.
    const double peak = wien_peak_nm(t);
    const double total = integrate(blackbody_spectrum(t), 0.05 * peak, 400.0 * peak);
    EXPECT_NEAR(total / blackbody_total_radiance(t), 1.0, 1e-6) << t << " K";
  }
}

TEST(Blackbody, FiniteAtExtremes) {
  for (double t : {1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6}) {
    for (double nm : {100.0, 200.0, 500.0, 1000.0, 1e4, 1e5}) {
      const double v = planck_radiance(nm, t);
      EXPECT_TRUE(std::isfinite(v)) << t << " K " << nm << " nm";
      EXPECT_GE(v, 0.0);
    }
    const auto n = normalized_blackbody_spectrum(t);
    EXPECT_NEAR(n(wien_peak_nm(t)), 1.0, 1e-12) << t << " K";
    EXPECT_TRUE(std::isfinite(n(100.0)));
    EXPECT_TRUE(std::isfinite(n(1e5)));
  }
  // The Rayleigh-Jeans limit (x << 1) and the Wien limit (x >> 1) are both reached without cancellation.
  EXPECT_GT(planck_radiance(1e5, 1e6), 0.0);
  EXPECT_EQ(planck_radiance(100.0, 1.0), 0.0);  // e^-143877 underflows: exactly 0, not NaN
  EXPECT_GT(planck_radiance(100.0, 1e3), 0.0);
}

TEST(Blackbody, RejectsBadTemperature) {
  EXPECT_THROW(blackbody_spectrum(0.0), std::invalid_argument);
  EXPECT_THROW(blackbody_spectrum(-5.0), std::invalid_argument);
  EXPECT_THROW(blackbody_spectrum(std::nan("")), std::invalid_argument);
  EXPECT_THROW(normalized_blackbody_spectrum(INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace candela
