#include "lights/spot_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "photometry/photometry.h"
#include "spectral/cie_illuminants.h"
#include "spectral/spectral_integration.h"
#include "spectral/wavelength_range.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Spectrum candela_d65(double cd) { return scale_to_photometric(*cie_illuminant("D65"), cd); }

// Illuminance on a horizontal plane at the foot of a spot pointing straight
// down from height h: E = I / h^2 per wavelength; 0 outside the cone.
TEST(SpotLight, IlluminanceUnderTheAxisAndOutsideTheCone) {
  const double h = 2.5, intensity_cd = 800.0;
  const Spectrum intensity = candela_d65(intensity_cd);
  const SpotLight light({0, h, 0}, {0, -3, 0}, 30 * kDeg, 20 * kDeg, intensity);
  const auto lambda = SampledWavelengths::sample_visible(0.6);
  const SampledSpectrum i = intensity.sample(lambda);
  const auto axis = light.sample_li({{0, 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(axis);
  EXPECT_TRUE(axis->delta);
  EXPECT_FLOAT_EQ(axis->distance, static_cast<float>(h));
  for (int k = 0; k < SampledSpectrum::kSize; ++k)
    EXPECT_NEAR(axis->radiance[k] * axis->wi.y, i[k] / (h * h), 1e-6 * i[k]) << lambda[k];
  // In lux: luminous intensity over h^2.
  EXPECT_NEAR(luminous_intensity(intensity).value / (h * h), intensity_cd / (h * h), 1e-9);

  // 15 deg off axis, inside the plateau: I cos^3 / h^2 on the plane.
  const double x15 = h * std::tan(15 * kDeg);
  const auto inside = light.sample_li({{static_cast<float>(x15), 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(inside);
  const double c = std::cos(15 * kDeg);
  EXPECT_NEAR(inside->radiance[0] * inside->wi.y, i[0] * c * c * c / (h * h), 1e-5 * i[0]);

  // 31 deg off axis: outside the 30 deg cone, nothing.
  const double x31 = h * std::tan(31 * kDeg);
  EXPECT_FALSE(light.sample_li({{static_cast<float>(x31), 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, lambda));
  // Behind the light.
  EXPECT_FALSE(light.sample_li({{0, 2 * h, 0}, {0, -1, 0}}, {0.5f, 0.5f}, lambda));
}

TEST(SpotLight, FalloffIsTheSquaredRampInCosine) {
  const SpotLight light({0, 0, 0}, {0, 0, 1}, 40 * kDeg, 10 * kDeg, candela_d65(1));
  const float ci = static_cast<float>(std::cos(10 * kDeg)), co = static_cast<float>(std::cos(40 * kDeg));
  EXPECT_FLOAT_EQ(light.falloff(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(light.falloff(ci), 1.0f);
  EXPECT_NEAR(light.falloff(0.5f * (ci + co)), 0.25f, 1e-5f);
  EXPECT_FLOAT_EQ(light.falloff(co), 0.0f);
  EXPECT_FLOAT_EQ(light.falloff(-1.0f), 0.0f);
}

// integral f d omega by the midpoint rule over cos theta.
double beam_by_quadrature(const SpotLight& light) {
  const int n = 200000;
  double sum = 0.0;
  for (int j = 0; j < n; ++j) sum += light.falloff(static_cast<float>(-1.0 + (j + 0.5) * 2.0 / n));
  return 2.0 * std::numbers::pi * sum * 2.0 / n;
}

TEST(SpotLight, FluxOfTheBeam) {
  const double cd = 1200.0;
  // No falloff: 2 pi I (1 - cos theta).
  const SpotLight hard({0, 0, 0}, {1, 1, 0}, 25 * kDeg, 25 * kDeg, candela_d65(cd));
  const double exact = 2.0 * std::numbers::pi * cd * (1.0 - std::cos(25 * kDeg));
  EXPECT_NEAR(hard.luminous_flux().value, exact, 1e-9 * exact);
  EXPECT_NEAR(beam_by_quadrature(hard) * cd, exact, 2e-4 * exact);
  // With falloff: the closed form against quadrature of the falloff itself.
  const SpotLight soft({0, 0, 0}, {1, 1, 0}, 50 * kDeg, 15 * kDeg, candela_d65(cd));
  EXPECT_NEAR(soft.luminous_flux().value, beam_by_quadrature(soft) * cd, 1e-4 * soft.luminous_flux().value);
  EXPECT_NEAR(spot_beam_solid_angle(50 * kDeg, 15 * kDeg) * cd, soft.luminous_flux().value, 1e-9);
  EXPECT_NEAR(soft.radiant_power(),
              spot_beam_solid_angle(50 * kDeg, 15 * kDeg) * integrate(candela_d65(cd), kLambdaMin, kLambdaMax), 1e-9);
}

// Emission sampling: E[I f / pdf] = integral I f d omega, and every
// direction is in the cone.
TEST(SpotLight, EmissionSamplingIsUnbiased) {
  const SpotLight light({1, 2, 3}, {0, -1, 0}, 50 * kDeg, 15 * kDeg, constant_spectrum(1.0));
  const auto lambda = SampledWavelengths::sample_visible(0.5);
  test::TestRandom rng(7);
  test::MeanEstimator mean;
  const float cos_cone = static_cast<float>(std::cos(50 * kDeg));
  for (int k = 0; k < 20000; ++k) {
    const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const auto s = light.sample_le({0.5f, 0.5f}, u, lambda);
    ASSERT_TRUE(s);
    ASSERT_GE(-s->direction.y, cos_cone - 1e-6f);
    EXPECT_NEAR(glm::length(s->direction), 1.0f, 1e-5f);
    mean.add(s->radiance[0] / s->pdf_direction);
  }
  const double exact = spot_beam_solid_angle(50 * kDeg, 15 * kDeg);
  EXPECT_LT(std::abs(mean.mean() - exact), 4 * mean.standard_error()) << mean.mean() << " vs " << exact;
}

TEST(SpotLight, RejectsBadAngles) {
  EXPECT_THROW(SpotLight({0, 0, 0}, {0, -1, 0}, 0.0, 0.0, constant_spectrum(1)), std::invalid_argument);
  EXPECT_THROW(SpotLight({0, 0, 0}, {0, -1, 0}, 0.3, 0.4, constant_spectrum(1)), std::invalid_argument);
  EXPECT_THROW(SpotLight({0, 0, 0}, {0, 0, 0}, 0.3, 0.2, constant_spectrum(1)), std::invalid_argument);
}

}  // namespace
}  // namespace candela
