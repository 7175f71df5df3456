#include "lights/light_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "lights/point_light.h"
#include "lights/uniform_environment.h"
#include "photometry/photometry.h"
#include "spectral/blackbody.h"
#include "support/test_random.h"

namespace candela {
namespace {

TEST(PointLight, InverseSquareAndFlux) {
  const Spectrum intensity = scale_to_photometric(blackbody_spectrum(2856.0), 1000.0);  // 1000 cd
  const PointLight light({0, 2, 0}, intensity);
  EXPECT_NEAR(light.luminous_flux().value, 4.0 * std::numbers::pi * 1000.0, 1e-6);
  const auto lambda = SampledWavelengths::sample_visible(0.3);
  const auto s = light.sample_li({{0, 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->delta);
  EXPECT_FLOAT_EQ(s->distance, 2.0f);
  EXPECT_NEAR(s->wi.y, 1.0f, 1e-6f);
  const auto i = intensity.sample(lambda);
  for (int k = 0; k < SampledSpectrum::kSize; ++k) EXPECT_NEAR(s->radiance[k], i[k] / 4.0f, 1e-6f * i[k]);
}

TEST(UniformEnvironment, CosineSamplingGivesExactIrradiance) {
  // E = integral L cos = pi L; with cosine sampling each sample's L cos / pdf is exactly pi L.
  const UniformEnvironment env(constant_spectrum(2.0), {0, 0, 0}, 10.0f);
  const auto lambda = SampledWavelengths::sample_uniform(0.3);
  const LightSampleContext ctx{{0, 0, 0}, {0, 0, 1}};
  test::TestRandom rng(1);
  for (int i = 0; i < 100; ++i) {
    const auto s = env.sample_li(ctx, {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())}, lambda);
    ASSERT_TRUE(s.has_value());
    const float c = glm::dot(s->wi, ctx.n);
    EXPECT_NEAR(s->radiance[0] * c / s->pdf, 2.0f * std::numbers::pi_v<float>, 1e-3f);
    EXPECT_NEAR(env.pdf_li(ctx, s->wi), s->pdf, 1e-5f);
  }
}

TEST(LightSampler, PowerProportionalSelection) {
  const PointLight a({0, 0, 0}, constant_spectrum(1.0)), b({1, 0, 0}, constant_spectrum(3.0));
  const LightSampler power({&a, &b}, LightSelection::power);
  EXPECT_NEAR(power.probability(0), 0.25f, 1e-6f);
  EXPECT_NEAR(power.probability(1), 0.75f, 1e-6f);
  EXPECT_EQ(power.sample(0.1f).light, &a);
  EXPECT_EQ(power.sample(0.3f).light, &b);
  const LightSampler uniform({&a, &b}, LightSelection::uniform);
  EXPECT_NEAR(uniform.probability(1), 0.5f, 1e-6f);
  EXPECT_EQ(LightSampler().sample(0.5f).light, nullptr);
}

// Spatial selection: each light weighs peak intensity |cos| / d^2 (with a share of the power choice kept), the
// probabilities of a point sum to 1, every light keeps at least its share of the power choice, and sample(ctx, u)
// over 200 000 evenly spaced u picks each light as often as probability(ctx, i) says (to the grid's step).
TEST(LightSampler, SpatialSelectionFollowsTheInverseSquareLaw) {
  const PointLight a({0, 1, 0}, constant_spectrum(1.0)), b({4, 1, 0}, constant_spectrum(1.0)),
      c({-3, 1, 2}, constant_spectrum(5.0));
  const UniformEnvironment sky(constant_spectrum(1e-3), {0, 0, 0}, 20.0f);
  const std::vector<const Light*> lights{&a, &b, &c, &sky};
  const LightSampler spatial(lights, LightSelection::spatial), power(lights, LightSelection::power);
  ASSERT_TRUE(spatial.spatial());
  EXPECT_FALSE(power.spatial());
  for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(4, 0, 0), glm::vec3(-3, 0.9f, 2), glm::vec3(50, 0, 0)}) {
    SCOPED_TRACE(p.x);
    const LightSampleContext ctx{p, {0, 1, 0}};
    double sum = 0.0, weights = 0.0;
    std::vector<double> w;
    for (const Light* l : lights) {
      const auto bounds = l->bounds();
      // Point lights: the exact irradiance up to a constant, I |cos| / d^2.
      const glm::dvec3 to = bounds ? glm::dvec3(bounds->centre) - glm::dvec3(p) : glm::dvec3(0.0);
      const double d2 = glm::dot(to, to), cosine = bounds ? std::abs(to.y) / std::sqrt(d2) : 0.0;
      w.push_back(bounds ? bounds->peak_intensity * cosine / d2 : l->irradiance_bound());
      weights += w.back();
    }
    constexpr double kShare = LightSampler::kSpatialPowerShare;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const double expected = (1.0 - kShare) * w[i] / weights + kShare * power.probability(i);
      EXPECT_NEAR(spatial.probability(ctx, i), expected, 1e-6 * expected + 1e-12) << i;
      EXPECT_GE(spatial.probability(ctx, i), 0.999f * static_cast<float>(kShare) * power.probability(i)) << i;
      sum += spatial.probability(ctx, i);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    constexpr int kN = 200000;
    std::vector<int> count(lights.size(), 0);
    for (int k = 0; k < kN; ++k) {
      const auto choice = spatial.sample(ctx, (static_cast<float>(k) + 0.5f) / kN);
      ASSERT_NE(choice.light, nullptr);
      EXPECT_EQ(choice.light, lights[choice.index]);
      EXPECT_FLOAT_EQ(choice.probability, spatial.probability(ctx, choice.index));
      ++count[choice.index];
    }
    for (std::size_t i = 0; i < lights.size(); ++i)
      EXPECT_NEAR(static_cast<double>(count[i]) / kN, spatial.probability(ctx, i), 3.0 / kN) << i;
  }
  // Under light a, a is the likely choice (light c, 5 times as strong, is 3.7 m away); under b, b.
  EXPECT_GT(spatial.probability({{0, 0, 0}, {0, 1, 0}}, 0), 0.6f);
  EXPECT_GT(spatial.probability({{4, 0, 0}, {0, 1, 0}}, 1), 0.6f);
  EXPECT_LT(spatial.probability({{4, 0, 0}, {0, 1, 0}}, 0), 0.1f);
  // The other selections ignore the point.
  const LightSampleContext far{{50, 0, 0}, {0, 1, 0}};
  for (float u : {0.05f, 0.3f, 0.7f, 0.95f}) {
    EXPECT_EQ(power.sample(far, u).index, power.sample(u).index);
    EXPECT_EQ(power.probability(far, 2), power.probability(2));
  }
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// The environment's radiant power is the expectation of its emission samples' weights, 4 pi^2 r^2 L.
TEST(UniformEnvironment, PowerMatchesEmissionSampling) {
  const UniformEnvironment env(constant_spectrum(2.0), {0, 0, 0}, 3.0f);
  test::TestRandom rng(9);
  test::MeanEstimator w;
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec2 a(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const glm::vec2 b(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const auto s = env.sample_le(a, b, lambda);
    ASSERT_TRUE(s.has_value());
    w.add(s->radiance[0] / (s->pdf_position * s->pdf_direction));
  }
  // Every weight is the same constant: the estimate is exact up to float rounding.
  const double per_nm = 4.0 * std::numbers::pi * std::numbers::pi * 9.0 * 2.0;
  EXPECT_NEAR(w.mean(), per_nm, 1e-4 * per_nm);
  EXPECT_NEAR(env.radiant_power(), per_nm * (kLambdaMax - kLambdaMin), 1e-6 * per_nm * (kLambdaMax - kLambdaMin));
}

}  // namespace
}  // namespace candela
