#include "lights/directional_light.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "geometry/frame.h"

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
  // Escaped rays never see a delta sun, not even along its direction.
  EXPECT_FALSE(sun.in_cone(s->wi));
  EXPECT_EQ(sun.pdf_li({{3, 0, 0}, {0, 1, 0}}, s->wi), 0.0f);
  EXPECT_TRUE(sun.radiance(s->wi, lambda).is_black());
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
    EXPECT_FALSE(s->delta);  // MIS with BSDF sampling
    ASSERT_GE(glm::dot(s->wi, -travel), cos_alpha - 1e-6f);
    ASSERT_EQ(sun.pdf_li({{0, 0, 0}, {0, 1, 0}}, s->wi), s->pdf);
    ASSERT_EQ(sun.radiance(s->wi, lambda)[0], s->radiance[0]);
    e.add(s->radiance[0] * s->wi.y / s->pdf);
  }
  EXPECT_LT(std::abs(e.mean() - 0.5), 4 * e.standard_error()) << e.mean() << " +- " << e.standard_error();
  EXPECT_LT(e.standard_error(), 1e-3);
}

// The disk's radiance is E / (pi sin^2 alpha), alpha the half angle: the
// cosine-weighted solid angle of the cone is int_0^alpha cos sin 2 pi = pi
// sin^2 alpha. Uniform inside the cone (up to its rim), zero outside.
TEST(DirectionalLight, DiskRadianceIsTheIrradianceOverPiSinSquaredAlpha) {
  for (double diameter_deg : {0.53, 20.0}) {
    const double alpha = 0.5 * diameter_deg * kDeg;
    const glm::vec3 travel = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    const DirectionalLight sun(travel, constant_spectrum(2.0), diameter_deg * kDeg, {0, 0, 0}, 1.0f);
    const auto lambda = SampledWavelengths::sample_visible(0.3);
    const double exact = 2.0 / (std::numbers::pi * std::sin(alpha) * std::sin(alpha));
    const glm::dvec3 axis = glm::normalize(glm::dvec3(-sun.direction()));
    glm::dvec3 t, b;
    orthonormal_basis(axis, t, b);
    const auto at = [&](double theta, double phi) {
      return glm::vec3(std::cos(theta) * axis + std::sin(theta) * (std::cos(phi) * t + std::sin(phi) * b));
    };
    const LightSampleContext ctx{{1, 2, 3}, {0, 1, 0}};
    for (double phi : {0.0, 1.0, 4.0}) {
      for (double f : {0.0, 0.5, 1.0 - 1e-4}) {
        const glm::vec3 w = at(f * alpha, phi);
        EXPECT_TRUE(sun.in_cone(w)) << diameter_deg << " " << f;
        EXPECT_NEAR(sun.radiance(w, lambda)[0], exact, 1e-6 * exact) << diameter_deg << " " << f;
        EXPECT_NEAR(sun.pdf_li(ctx, w), 1.0 / (2 * std::numbers::pi * (1 - std::cos(alpha))), 1e-5 * sun.pdf_li(ctx, w));
      }
      const glm::vec3 out = at((1.0 + 1e-4) * alpha, phi);
      EXPECT_FALSE(sun.in_cone(out));
      EXPECT_TRUE(sun.radiance(out, lambda).is_black());
      EXPECT_EQ(sun.pdf_li(ctx, out), 0.0f);
    }
    EXPECT_TRUE(sun.radiance(sun.direction(), lambda).is_black());  // the opposite direction
    const auto s = sun.sample_li(ctx, {0.5f, 0.5f}, lambda);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->radiance[0], exact, 1e-6 * exact);
  }
}

// The solid-angle pdf integrates to 1 over the sphere: Monte Carlo with
// directions uniform over the sphere (a 60 deg disk) and uniform over a cap of
// three times the half angle about the axis (the 0.53 deg sun).
TEST(DirectionalLight, DiskPdfIntegratesToOne) {
  const LightSampleContext ctx{{0, 0, 0}, {0, 0, 1}};
  {
    const DirectionalLight wide({1, 2, -3}, constant_spectrum(1.0), 60 * kDeg, {0, 0, 0}, 1.0f);
    test::TestRandom rng(21);
    test::MeanEstimator integral;
    for (int k = 0; k < 1000000; ++k) {
      const double z = 1.0 - 2.0 * rng.uniform(), phi = 2.0 * std::numbers::pi * rng.uniform();
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const glm::vec3 w(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)), static_cast<float>(z));
      integral.add(static_cast<double>(wide.pdf_li(ctx, w)) * 4.0 * std::numbers::pi);
    }
    std::printf("[ figures  ] 60 deg disk: int pdf = %.5f +- %.5f (exact 1)\n", integral.mean(), integral.standard_error());
    EXPECT_LT(std::abs(integral.mean() - 1.0), 4 * integral.standard_error());
    EXPECT_LT(integral.standard_error(), 0.005);
  }
  {
    const double alpha = 0.5 * 0.53 * kDeg, beta = 3 * alpha;
    const DirectionalLight sun({0.3f, -1.0f, 0.2f}, constant_spectrum(1.0), 2 * alpha, {0, 0, 0}, 1.0f);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(-sun.direction()));
    glm::dvec3 t, b;
    orthonormal_basis(axis, t, b);
    const double cap = 2 * std::numbers::pi * 2 * std::pow(std::sin(0.5 * beta), 2);  // 2 pi (1 - cos beta)
    test::TestRandom rng(22);
    test::MeanEstimator integral;
    for (int k = 0; k < 100000; ++k) {
      const double theta = 2 * std::asin(std::sqrt(rng.uniform()) * std::sin(0.5 * beta));
      const double phi = 2.0 * std::numbers::pi * rng.uniform();
      const glm::vec3 w(std::cos(theta) * axis + std::sin(theta) * (std::cos(phi) * t + std::sin(phi) * b));
      integral.add(static_cast<double>(sun.pdf_li(ctx, w)) * cap);
    }
    std::printf("[ figures  ] 0.53 deg sun: int pdf = %.5f +- %.5f (exact 1)\n", integral.mean(), integral.standard_error());
    EXPECT_LT(std::abs(integral.mean() - 1.0), 4 * integral.standard_error());
    EXPECT_LT(integral.standard_error(), 0.02);
  }
}

// sample_li draws directions with the density pdf_li reports: uniform in the
// cone. Chi-square over 10 bands of equal solid angle (equal steps of
// 1 - cos theta) times 8 azimuth sectors: 80 bins of expected count N / 80.
// The statistic has mean 79 and standard deviation sqrt(158) = 12.6 for a
// correct sampler; the bound is mean + 4 sigma.
TEST(DirectionalLight, DiskSamplesMatchThePdf) {
  for (double diameter_deg : {0.53, 20.0}) {
    const double alpha = 0.5 * diameter_deg * kDeg;
    const DirectionalLight sun({0.3f, -1.0f, 0.2f}, constant_spectrum(1.0), diameter_deg * kDeg, {0, 0, 0}, 1.0f);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(-sun.direction()));
    glm::dvec3 t, b;
    orthonormal_basis(axis, t, b);
    const auto lambda = SampledWavelengths::sample_visible(0.5);
    const LightSampleContext ctx{{0, 0, 0}, {0, 1, 0}};
    constexpr int kBands = 10, kSectors = 8, kSamples = 80000;
    std::vector<int> count(kBands * kSectors, 0);
    test::TestRandom rng(31);
    for (int k = 0; k < kSamples; ++k) {
      const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
      const auto s = sun.sample_li(ctx, u, lambda);
      ASSERT_TRUE(s);
      ASSERT_EQ(sun.pdf_li(ctx, s->wi), s->pdf);
      const glm::dvec3 w(s->wi);
      const double theta = std::atan2(glm::length(glm::cross(w, axis)), glm::dot(w, axis));
      const double v = std::pow(std::sin(0.5 * theta) / std::sin(0.5 * alpha), 2);  // (1 - cos theta) / (1 - cos alpha)
      double phi = std::atan2(glm::dot(w, b), glm::dot(w, t));
      if (phi < 0) phi += 2 * std::numbers::pi;
      const int band = std::min(kBands - 1, static_cast<int>(v * kBands));
      const int sector = std::min(kSectors - 1, static_cast<int>(phi / (2 * std::numbers::pi) * kSectors));
      ++count[static_cast<std::size_t>(band * kSectors + sector)];
    }
    const double expected = static_cast<double>(kSamples) / (kBands * kSectors);
    double chi2 = 0.0;
    for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
    const double dof = kBands * kSectors - 1;
    std::printf("[ figures  ] %.2f deg disk: chi2 = %.1f (dof %.0f, bound %.1f)\n", diameter_deg, chi2, dof,
                dof + 4 * std::sqrt(2 * dof));
    EXPECT_LT(chi2, dof + 4 * std::sqrt(2 * dof)) << diameter_deg;
  }
}

// Below kMinHalfAngle the cone is treated as a delta light.
TEST(DirectionalLight, VanishingDiskIsADeltaLight) {
  const DirectionalLight sun({0, -1, 0}, constant_spectrum(1.0), 1e-9, {0, 0, 0}, 1.0f);
  EXPECT_TRUE(sun.is_delta());
  const auto s = sun.sample_li({{0, 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, SampledWavelengths::sample_visible(0.5));
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  EXPECT_FLOAT_EQ(s->radiance[0], 1.0f);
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
      EXPECT_NEAR(s->cos_emission, std::abs(glm::dot(s->normal, s->direction)), 2e-6f);
      flux.add(s->flux_weight()[0]);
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
