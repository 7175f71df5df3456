#include "lights/cie_overcast_sky.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "materials/hemisphere_sampling.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

glm::vec2 u2(test::TestRandom& rng) {
  return {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())};
}

// Illuminance (lx) on a surface with normal n under the sky: Monte Carlo over sample_li.
test::MeanEstimator illuminance(const CieOvercastSky& sky, glm::vec3 n, int samples, std::uint64_t seed) {
  const auto lambda = SampledWavelengths::sample_visible(0.42);
  const float s0 = sky.spectral_shape().sample(lambda)[0];
  const LightSampleContext ctx{{0, 0, 0}, n};
  test::TestRandom rng(seed);
  test::MeanEstimator e;
  for (int i = 0; i < samples; ++i) {
    const auto s = sky.sample_li(ctx, u2(rng), lambda);
    if (!s) {
      e.add(0.0);
      continue;
    }
    EXPECT_NEAR(sky.pdf_li(ctx, s->wi), s->pdf, 1e-4f * s->pdf);
    const double luminance = static_cast<double>(s->radiance[0] / s0);
    e.add(luminance * std::max(0.0, static_cast<double>(glm::dot(s->wi, n))) / static_cast<double>(s->pdf));
  }
  return e;
}

TEST(CieOvercastSky, GradationAndConversions) {
  const CieOvercastSky sky(Luminance{3000.0}, CieOvercastSky::default_shape(), {0, 0, 0}, 10.0f);
  EXPECT_DOUBLE_EQ(sky.luminance({0, 1, 0}), 3000.0);
  EXPECT_DOUBLE_EQ(sky.luminance({1, 0, 0}), 1000.0);
  EXPECT_DOUBLE_EQ(sky.luminance({0, 1, 0}) / sky.luminance({0, 0, 1}), 3.0);  // zenith / horizon
  EXPECT_NEAR(sky.luminance(glm::normalize(glm::vec3(1, 1, 0))), 3000.0 * (1 + 2 * std::sin(kPi / 4)) / 3, 1e-3);
  EXPECT_DOUBLE_EQ(sky.luminance(glm::normalize(glm::vec3(1, -0.01f, 0))), 0.0);  // below the horizon: black
  EXPECT_NEAR(sky.horizontal_illuminance().value, 7.0 * kPi * 3000.0 / 9.0, 1e-9);
  const auto e = CieOvercastSky::from_horizontal_illuminance(Illuminance{10000.0}, CieOvercastSky::default_shape(),
                                                             {0, 0, 0}, 10.0f);
  EXPECT_NEAR(e.zenith_luminance().value, 9.0 * 10000.0 / (7.0 * kPi), 1e-9);
  EXPECT_NEAR(e.horizontal_illuminance().value, 10000.0, 1e-9);
  // The spectral radiance is the normalised shape times the luminance.
  const auto lambda = SampledWavelengths::sample_visible(0.2);
  const auto l = sky.radiance({0, 1, 0}, lambda);
  const auto s = sky.spectral_shape().sample(lambda);
  for (int k = 0; k < SampledSpectrum::kSize; ++k) EXPECT_NEAR(l[k], 3000.0f * s[k], 1e-6f * l[k]);
}

TEST(CieOvercastSky, HorizontalIlluminanceByMonteCarlo) {
  const CieOvercastSky sky(Luminance{3000.0}, CieOvercastSky::default_shape(), {0, 0, 0}, 10.0f);
  const auto e = illuminance(sky, {0, 1, 0}, 200000, 11);
  const double expected = 7.0 * kPi * 3000.0 / 9.0;
  EXPECT_NEAR(e.mean(), expected, 4.0 * e.standard_error());
  EXPECT_LT(e.standard_error() / expected, 2e-3);
}

TEST(CieOvercastSky, VerticalIlluminanceByMonteCarlo) {
  // A vertical surface: E_v = L_z (pi / 6 + 4 / 9), E_v / E_h = 0.396.
  const CieOvercastSky sky(Luminance{3000.0}, CieOvercastSky::default_shape(), {0, 0, 0}, 10.0f);
  const auto e = illuminance(sky, {1, 0, 0}, 200000, 12);
  EXPECT_NEAR(e.mean(), 3000.0 * (kPi / 6 + 4.0 / 9.0), 4.0 * e.standard_error());
}

TEST(CieOvercastSky, SkySamplingIsExactWithoutANormal) {
  // Sampling the gradation exactly: L / pdf = 4 pi L_z / 3 for every sample.
  const CieOvercastSky sky(Luminance{900.0}, CieOvercastSky::default_shape(), {0, 0, 0}, 10.0f,
                           glm::vec3(0, 0, 2));  // z up
  const auto lambda = SampledWavelengths::sample_visible(0.6);
  const float s0 = sky.spectral_shape().sample(lambda)[0];
  const LightSampleContext ctx{{1, 2, 3}, {0, 0, 0}};
  test::TestRandom rng(3);
  for (int i = 0; i < 1000; ++i) {
    const auto s = sky.sample_li(ctx, u2(rng), lambda);
    ASSERT_TRUE(s.has_value());
    EXPECT_GE(s->wi.z, 0.0f);
    EXPECT_TRUE(std::isinf(s->distance));
    EXPECT_NEAR(s->radiance[0] / s0 / s->pdf, 4.0 * kPi * 900.0 / 3.0, 1e-3 * 4.0 * kPi * 900.0 / 3.0);
    EXPECT_NEAR(sky.pdf_li(ctx, s->wi), s->pdf, 1e-5f);
  }
  // The pdf integrates to 1 over the sphere.
  test::MeanEstimator integral;
  for (int i = 0; i < 100000; ++i)
    integral.add(static_cast<double>(sky.pdf_li(ctx, sample_uniform_sphere(u2(rng))) / uniform_sphere_pdf()));
  EXPECT_NEAR(integral.mean(), 1.0, 4.0 * integral.standard_error());
}

TEST(CieOvercastSky, EmissionSamplingCarriesTheFlux) {
  const CieOvercastSky sky(Luminance{900.0}, CieOvercastSky::default_shape(), {0, 0, 0}, 5.0f);
  const auto lambda = SampledWavelengths::sample_visible(0.6);
  const float s0 = sky.spectral_shape().sample(lambda)[0];
  test::TestRandom rng(5);
  for (int i = 0; i < 1000; ++i) {
    const auto s = sky.sample_le(u2(rng), u2(rng), lambda);
    ASSERT_TRUE(s.has_value());
    EXPECT_LE(s->direction.y, 0.0f);  // travelling down from the sky
    EXPECT_LE(glm::length(s->origin), 5.0f * std::sqrt(2.0f) + 1e-3f);
    const double weight = static_cast<double>(s->radiance[0] / s0 / (s->pdf_position * s->pdf_direction));
    EXPECT_NEAR(weight, sky.luminous_flux().value, 1e-3 * sky.luminous_flux().value);
  }
  EXPECT_NEAR(sky.luminous_flux().value, kPi * 25.0 * 4.0 * kPi * 900.0 / 3.0, 1e-6);
  EXPECT_NE(sky.describe().find("900 cd/m2"), std::string::npos) << sky.describe();
}

}  // namespace
}  // namespace candela
