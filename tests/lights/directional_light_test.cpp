#include "lights/directional_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "photometry/photometry.h"
#include "spectral/cie_illuminants.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(DirectionalLight, DeltaSunGivesItsIrradianceAlongItsDirection) {
  const Spectrum e = scale_to_photometric(*cie_illuminant("D65"), 100000.0);  // 100 klx
  const DirectionalLight sun({0, -1, 1}, e, 0.0, {0, 0, 0}, 10.0f);
  EXPECT_TRUE(sun.is_delta());
  const auto lambda = SampledWavelengths::sample_visible(0.2);
  const auto s = sun.sample_li({{3, 0, 0}, {0, 1, 0}}, {0.3f, 0.9f}, lambda);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  EXPECT_FLOAT_EQ(s->pdf, 1.0f);
  EXPECT_TRUE(std::isinf(s->distance));
  EXPECT_NEAR(s->wi.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(s->wi.z, -std::sqrt(0.5f), 1e-6f);
  EXPECT_GT(glm::length(s->p_light - glm::vec3(3, 0, 0)), 20.0f);  // beyond the scene
  const SampledSpectrum ev = e.sample(lambda);
  for (int k = 0; k < SampledSpectrum::kSize; ++k) EXPECT_NEAR(s->radiance[k], ev[k], 1e-6 * ev[k]);
  EXPECT_NEAR(sun.luminous_flux().value, 100000.0 * std::numbers::pi * 100.0, 1e-3);
}

// A disk sun of angular diameter 20 deg whose centre is 60 deg from the
// normal: the irradiance on the plane is exactly E cos 60 (the cap is above
// the horizon), and every sampled direction lies in the cap.
TEST(DirectionalLight, DiskSunSamplesItsCapAndKeepsTheIrradiance) {
  const glm::vec3 travel(-std::sin(60 * kDeg), -std::cos(60 * kDeg), 0.0);
  const DirectionalLight sun(travel, constant_spectrum(1.0), 20 * kDeg, {0, 0, 0}, 1.0f);
  EXPECT_FALSE(sun.is_delta());
  const auto lambda = SampledWavelengths::sample_visible(0.5);
  test::TestRandom rng(3);
  test::MeanEstimator e;
  const float cos_alpha = static_cast<float>(std::cos(10 * kDeg));
  for (int k = 0; k < 20000; ++k) {
    const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const auto s = sun.sample_li({{0, 0, 0}, {0, 1, 0}}, u, lambda);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->delta);  // NEE only
    ASSERT_GE(glm::dot(s->wi, -travel), cos_alpha - 1e-6f);
    e.add(s->radiance[0] * s->wi.y / s->pdf);
  }
  EXPECT_LT(std::abs(e.mean() - 0.5), 4 * e.standard_error()) << e.mean() << " +- " << e.standard_error();
  EXPECT_LT(e.standard_error(), 1e-3);
}

// Emission sampling: the flux through the bounding disk, E pi r^2, in expectation.
TEST(DirectionalLight, EmissionSamplingCarriesItsPower) {
  const float r = 2.0f;
  for (double diameter : {0.0, 30.0}) {
    const DirectionalLight sun({0, 0, -1}, constant_spectrum(1.0), diameter * kDeg, {1, 1, 1}, r);
    const auto lambda = SampledWavelengths::sample_visible(0.5);
    test::TestRandom rng(11);
    test::MeanEstimator flux;
    for (int k = 0; k < 20000; ++k) {
      const glm::vec2 up(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
      const glm::vec2 ud(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
      const auto s = sun.sample_le(up, ud, lambda);
      ASSERT_TRUE(s);
      ASSERT_LE(glm::length(s->origin - glm::vec3(1, 1, 1)), r * std::sqrt(2.0f) + 1e-4f);
      flux.add(s->radiance[0] * std::abs(glm::dot(s->normal, s->direction)) / (s->pdf_position * s->pdf_direction));
    }
    const double exact = std::numbers::pi * r * r;
    EXPECT_LT(std::abs(flux.mean() - exact), 4 * flux.standard_error() + 1e-5 * exact) << diameter << ": " << flux.mean();
  }
}

TEST(DirectionalLight, RejectsBadArguments) {
  EXPECT_THROW(DirectionalLight({0, 0, 0}, constant_spectrum(1), 0.0, {0, 0, 0}, 1.0f), std::invalid_argument);
  EXPECT_THROW(DirectionalLight({0, -1, 0}, constant_spectrum(1), std::numbers::pi, {0, 0, 0}, 1.0f), std::invalid_argument);
  EXPECT_THROW(DirectionalLight({0, -1, 0}, constant_spectrum(1), -0.1, {0, 0, 0}, 1.0f), std::invalid_argument);
}

}  // namespace
}  // namespace candela
