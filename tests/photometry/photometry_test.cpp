#include "photometry/photometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "photometry/photometric_constants.h"
#include "spectral/blackbody.h"
#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/line_spectrum.h"
#include "support/test_random.h"

namespace candela {
namespace {

TEST(Photometry, OneWattAt555nmIs683Lumens) {
  // A narrow line carries 1 W in all; V is 1 at its centre. V has a kink at
  // 555 nm (slopes ~1e-3 /nm either side), so a line of width sigma sees
  // V lowered by ~1e-3 * sigma * sqrt(2/pi): 2.3e-5 lm for FWHM 1e-4 nm.
  EXPECT_NEAR(luminous_flux(line_spectrum(555.0, 1e-4)).value, 683.0, 1e-4);
  EXPECT_NEAR(luminous_flux(line_spectrum(507.0, 1e-4), Vision::scotopic).value, 1700.0, 1e-4);
  // K'_m V'(555) = 683 lm/W: the two scales agree at 555 nm, by construction of K'_m.
  EXPECT_NEAR(kKmScotopic * scotopic_v()(555.0), 683.0, 1.0);
}

TEST(Photometry, QuantitiesCarryTheirUnits) {
  const auto s = line_spectrum(555.0, 1e-4);
  EXPECT_STREQ(LuminousFlux::symbol, "lm");
  EXPECT_STREQ(LuminousIntensity::symbol, "cd");
  EXPECT_STREQ(Illuminance::symbol, "lx");
  EXPECT_STREQ(Luminance::symbol, "cd/m2");
  EXPECT_NEAR(luminance(s).value, 683.0, 1e-3);
  EXPECT_NEAR(illuminance(s).value, 683.0, 1e-3);
  EXPECT_NEAR(luminous_intensity(s).value, 683.0, 1e-3);
  EXPECT_NEAR(luminous_exitance(s).value, 683.0, 1e-3);
}

TEST(Photometry, BlackbodyEfficacyPeaksNear6600K) {
  double best_t = 0, best = 0;
  for (double t = 5000; t <= 8000; t += 10) {
    const double e = blackbody_luminous_efficacy(t).value;
    if (e > best) best = e, best_t = t;
  }
  EXPECT_NEAR(best_t, 6600.0, 150.0);
  EXPECT_NEAR(best, 95.0, 1.0);
  // A 2856 K source (incandescent, illuminant A) has about 16.4 lm per radiant watt.
  EXPECT_NEAR(blackbody_luminous_efficacy(2856.0).value, 16.45, 0.1);
}

TEST(Photometry, EqualEnergyEfficacyOverTheVisible) {
  // K_m * integral_{380}^{780} V / 400 nm, with integral V = 106.857 nm (V is ~0 outside 380-780).
  const double e = luminous_efficacy(*cie_illuminant("E"), 380.0, 780.0).value;
  EXPECT_NEAR(e, kKm * 106.857 / 400.0, 0.05);
}

TEST(Photometry, ScalingToARequestedValue) {
  // "blackbody 2856 K at 1000 cd" becomes an absolute spectral intensity in W/(sr nm).
  const Spectrum shape = blackbody_spectrum(2856.0);
  const Spectrum absolute = scale_to_photometric(shape, 1000.0);
  EXPECT_NEAR(luminous_intensity(absolute).value, 1000.0, 1e-9);
  const Spectrum scotopic = scale_to_photometric(shape, 50.0, Vision::scotopic);
  EXPECT_NEAR(luminance(scotopic, Vision::scotopic).value, 50.0, 1e-9);
  EXPECT_EQ(photometric_scale(shape, 0.0), 0.0);
  EXPECT_THROW(photometric_scale(shape, -1.0), std::invalid_argument);
  EXPECT_THROW(photometric_scale(shape, std::nan("")), std::invalid_argument);
  // No luminous content: a line in the far infrared cannot be given 1 cd.
  EXPECT_THROW(photometric_scale(line_spectrum(1500.0, 1.0), 1.0), std::invalid_argument);
}

TEST(Photometry, MonteCarloEstimateConverges) {
  const Spectrum s = scale_to_photometric(*cie_illuminant("D65"), 100.0);  // 100 cd/m2 as a radiance
  for (auto vision : {Vision::photopic, Vision::scotopic}) {
    const double exact = photometric_integral(s, vision);
    test::TestRandom rng(11);
    test::MeanEstimator e;
    for (int i = 0; i < 100000; ++i) {
      const auto lambda = SampledWavelengths::sample_visible(rng.uniform());
      e.add(estimate_photometric(s.sample(lambda), lambda, vision));
    }
    EXPECT_LT(std::abs(e.mean() - exact), 4 * e.standard_error());
    EXPECT_LT(e.standard_error(), 0.01 * exact);
  }
}

}  // namespace
}  // namespace candela
