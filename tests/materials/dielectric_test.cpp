#include "materials/dielectric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>
#include <numbers>

#include "materials/fresnel.h"
#include "spectral/wavelength_range.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

glm::vec3 incident(double theta_deg, double side = 1.0) {
  const double t = theta_deg * kDeg;
  return glm::vec3(static_cast<float>(std::sin(t) * std::cos(0.4)), static_cast<float>(std::sin(t) * std::sin(0.4)),
                   static_cast<float>(side * std::cos(t)));
}

// Reflected + transmitted weights, stratified over u_lobe: in importance mode
// every weight is 1, so the mean is exactly 1; in radiance mode the mean is
// F + (1 - F) / eta'^2, eta' the index of the far side over the near one.
TEST(Dielectric, WhiteFurnaceInImportanceAndRadianceModes) {
  const float n = 1.5f;
  const Dielectric glass(IndexOfRefraction::constant(n));
  EXPECT_TRUE(glass.is_specular());
  const int samples = 20000;
  for (double side : {1.0, -1.0})
    for (double angle : {0.0, 30.0, 41.0, 42.0, 60.0, 85.0}) {
      const glm::vec3 wo = incident(angle, side);
      const float f = fresnel_dielectric(wo.z, n);
      const double etap = side > 0 ? n : 1.0 / n;
      double importance = 0.0, radiance = 0.0;
      int reflected = 0;
      for (int i = 0; i < samples; ++i) {
        const float u = (static_cast<float>(i) + 0.5f) / samples;
        auto l1 = SampledWavelengths::sample_uniform(0.3), l2 = l1;
        const auto si = glass.sample_importance(wo, u, {0.5f, 0.5f}, l1);
        const auto sr = glass.sample(wo, u, {0.5f, 0.5f}, l2);
        ASSERT_TRUE(si && sr);
        EXPECT_FALSE(l1.secondary_terminated());  // not dispersive: every wavelength kept
        EXPECT_FALSE(sr->wavelength_dependent);
        const bool refl = same_hemisphere(wo, sr->wi);
        reflected += refl;
        for (int k = 0; k < SampledSpectrum::kSize; ++k) {
          ASSERT_NEAR(si->weight()[k], 1.0f, 1e-6f);
          ASSERT_NEAR(sr->weight()[k], refl ? 1.0f : static_cast<float>(1.0 / (etap * etap)), 1e-6f);
        }
        importance += si->weight()[0];
        radiance += sr->weight()[0];
      }
      importance /= samples;
      radiance /= samples;
      EXPECT_NEAR(importance, 1.0, 1e-6) << angle << " " << side;
      const double expected = f + (1.0 - f) / (etap * etap);
      EXPECT_NEAR(radiance, expected, 1.0 / samples + 1e-6) << angle << " " << side;
      EXPECT_NEAR(static_cast<double>(reflected) / samples, f, 1.0 / samples) << angle << " " << side;
      if (side < 0 && angle > 41.82) {
        EXPECT_EQ(reflected, samples);  // total internal reflection
      }
      if (angle == 30.0) {
        std::cout << "[ figures  ] dielectric n 1.5 at 30 deg from " << (side > 0 ? "outside" : "inside") << ": F " << f
                  << ", mean weight radiance " << radiance << " (expected " << expected << "), importance "
                  << importance << "\n";
      }
    }
}

TEST(Dielectric, DirectionsFollowTheLawsOfReflectionAndRefraction) {
  const double n = 1.7;
  const Dielectric glass(IndexOfRefraction::constant(n));
  for (double side : {1.0, -1.0})
    for (double angle : {0.0, 20.0, 35.0, 50.0, 80.0}) {
      const glm::vec3 wo = incident(angle, side);
      auto lambda = SampledWavelengths::sample_uniform(0.5);
      const auto r = glass.sample(wo, 0.0f, {0, 0}, lambda);  // u_lobe 0 < F: reflection
      ASSERT_TRUE(r);
      EXPECT_TRUE(r->delta);
      EXPECT_FLOAT_EQ(r->wi.x, -wo.x);
      EXPECT_FLOAT_EQ(r->wi.y, -wo.y);
      EXPECT_FLOAT_EQ(r->wi.z, wo.z);
      const double etap = side > 0 ? n : 1.0 / n;
      const double sin_t = std::sin(angle * kDeg) / etap;
      const auto t = glass.sample(wo, 0.99999f, {0, 0}, lambda);
      ASSERT_TRUE(t);
      if (sin_t >= 1.0) {
        EXPECT_TRUE(same_hemisphere(wo, t->wi));  // total internal reflection
        continue;
      }
      EXPECT_FALSE(same_hemisphere(wo, t->wi));
      EXPECT_NEAR(glm::length(t->wi), 1.0f, 1e-6f);
      // Snell's law, and wi in the plane of incidence on the far side of the normal.
      const double st = std::hypot(static_cast<double>(t->wi.x), static_cast<double>(t->wi.y));
      EXPECT_NEAR(st, sin_t, 1e-6);
      if (angle > 0.0) {
        EXPECT_NEAR(t->wi.x * wo.y - t->wi.y * wo.x, 0.0f, 1e-6f);
        EXPECT_LT(t->wi.x * wo.x + t->wi.y * wo.y, 0.0f);
      }
      // Reversibility: refracting the refracted ray back gives wo.
      auto l2 = lambda;
      const auto back = glass.sample(t->wi, 0.99999f, {0, 0}, l2);
      ASSERT_TRUE(back);
      EXPECT_NEAR(glm::dot(back->wi, wo), 1.0f, 1e-6f);
      EXPECT_TRUE(glass.eval(wo, t->wi, lambda).is_black());
      EXPECT_EQ(glass.pdf(wo, t->wi, lambda), 0.0f);
    }
}

// The N-BK7 Sellmeier formula evaluated here, apart from the library (Schott
// coefficients, lambda in um, C in um^2).
double bk7(double nm) {
  const double l2 = nm * nm * 1e-6;
  return std::sqrt(1.0 + 1.03961212 * l2 / (l2 - 0.00600069867) + 0.231792344 * l2 / (l2 - 0.0200179144) +
                   1.01046945 * l2 / (l2 - 103.560653));
}

// Local frame of a prism face with outward normal n in the x-z plane.
struct Face {
  glm::dvec3 n, x, y{0.0, 1.0, 0.0};
  explicit Face(glm::dvec3 normal) : n(normal), x(normal.z, 0.0, -normal.x) {}
  glm::vec3 local(const glm::dvec3& v) const {
    return glm::vec3(static_cast<float>(glm::dot(v, x)), static_cast<float>(glm::dot(v, y)),
                     static_cast<float>(glm::dot(v, n)));
  }
  glm::dvec3 world(const glm::vec3& v) const { return double(v.x) * x + double(v.y) * y + double(v.z) * n; }
};

// Refraction through the surface until the transmitted branch is taken.
std::optional<BsdfSample> transmit(const Dielectric& d, const glm::vec3& wo, SampledWavelengths& lambda,
                                   test::TestRandom& rng) {
  for (int tries = 0; tries < 1000; ++tries) {
    auto s = d.sample_importance(wo, static_cast<float>(rng.uniform()), {0.5f, 0.5f}, lambda);
    if (s && !same_hemisphere(wo, s->wi)) return s;
  }
  return std::nullopt;
}

TEST(Dielectric, Bk7PrismDispersesAWhiteLineSource) {
  // An equilateral BK7 prism (apex A = 60 deg, apex up), a ray of the white
  // line source arriving on the left face at theta_1 = 50 deg. Through both
  // faces, each wavelength must leave along the direction Snell's law gives
  // with its own index: deviation delta = theta_1 + theta_4 - A, with
  // sin(theta_2) = sin(theta_1) / n, theta_3 = A - theta_2, sin(theta_4) = n sin(theta_3).
  const Dielectric prism(*named_glass("BK7"));
  const double apex = 60.0 * kDeg, theta1 = 50.0 * kDeg;
  const Face left(glm::dvec3(-std::cos(apex / 2), 0.0, std::sin(apex / 2)));
  const Face right(glm::dvec3(std::cos(apex / 2), 0.0, std::sin(apex / 2)));
  const glm::dvec3 up_left(std::sin(apex / 2), 0.0, std::cos(apex / 2));  // along the left face, toward the apex
  const glm::dvec3 d0 = std::cos(theta1) * -left.n + std::sin(theta1) * up_left;
  test::TestRandom rng(31);
  double previous_deviation = 1e9;
  for (double nm : {450.0, 550.0, 650.0}) {
    auto lambda = SampledWavelengths::sample_uniform((nm - kLambdaMin) / (kLambdaMax - kLambdaMin));
    ASSERT_NEAR(lambda[0], nm, 1e-3);
    const float hero_pdf = lambda.pdf(0);
    const double n = bk7(lambda[0]);
    EXPECT_NEAR(prism.ior()(lambda[0]), n, 1e-12);

    // Entering the left face from outside.
    const auto s1 = transmit(prism, left.local(-d0), lambda, rng);
    ASSERT_TRUE(s1);
    EXPECT_TRUE(s1->wavelength_dependent);
    EXPECT_TRUE(lambda.secondary_terminated());
    EXPECT_FLOAT_EQ(lambda.pdf(0), hero_pdf / SampledWavelengths::kSize);
    const glm::dvec3 d1 = glm::normalize(left.world(s1->wi));
    const double theta2 = std::asin(std::sin(theta1) / n);
    const glm::dvec3 d1_expected = std::cos(theta2) * -left.n + std::sin(theta2) * up_left;
    EXPECT_NEAR(glm::dot(d1, d1_expected), 1.0, 1e-6) << nm;

    // Leaving through the right face from inside.
    const glm::vec3 wo2 = right.local(-d1);
    EXPECT_LT(wo2.z, 0.0f);
    const auto s2 = transmit(prism, wo2, lambda, rng);
    ASSERT_TRUE(s2);
    const glm::dvec3 d2 = glm::normalize(right.world(s2->wi));
    const double theta3 = apex - theta2;
    const double theta4 = std::asin(n * std::sin(theta3));
    EXPECT_NEAR(glm::dot(d2, right.n), std::cos(theta4), 2e-6) << nm;
    EXPECT_NEAR(d2.y, 0.0, 1e-6);
    const double deviation = std::acos(std::clamp(glm::dot(d0, d2), -1.0, 1.0));
    EXPECT_NEAR(deviation, theta1 + theta4 - apex, 1e-5) << nm;
    // Blue is deviated more than green, green more than red (normal dispersion).
    EXPECT_LT(deviation, previous_deviation - 0.1 * kDeg);
    previous_deviation = deviation;
    std::cout << "[ figures  ] BK7 prism, " << nm << " nm: n " << n << ", deviation " << deviation / kDeg << " deg\n";
  }
}

TEST(Dielectric, FiniteAtGrazingIncidence) {
  const Dielectric glass(*named_glass("fused silica"));
  test::TestRandom rng(41);
  for (float z : {1e-7f, 1e-4f, -1e-7f, -1e-4f}) {
    const glm::vec3 wo = glm::normalize(glm::vec3(std::sqrt(1.0f - z * z), 0.0f, z));
    for (int i = 0; i < 200; ++i) {
      auto lambda = SampledWavelengths::sample_uniform(rng.uniform());
      const auto s = glass.sample(wo, static_cast<float>(rng.uniform()), {0.5f, 0.5f}, lambda);
      if (!s) continue;
      ASSERT_TRUE(s->weight().is_finite() && s->weight().min_value() >= 0.0f) << z;
      ASSERT_TRUE(std::isfinite(s->wi.x) && std::isfinite(s->wi.z));
    }
  }
  auto lambda = SampledWavelengths::sample_uniform(0.5);
  EXPECT_FALSE(glass.sample({1, 0, 0}, 0.5f, {0.5f, 0.5f}, lambda).has_value());
  EXPECT_THROW(Dielectric(IndexOfRefraction::constant(-1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace candela
