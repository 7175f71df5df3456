// What a photon tracer reads from a prepared scene: the power-proportional
// emission sampler (whatever next-event selection the scene was built with)
// and the bounds that the lights at infinity emit through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>
#include <numbers>

#include "lights/uniform_environment.h"
#include "scenes/scene.h"
#include "spectral/spectral_integration.h"
#include "spectral/wavelength_range.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

LightDescription point_light(glm::vec3 position, double intensity) {
  LightDescription l;
  l.kind = LightDescription::Kind::point;
  l.position = position;
  l.spectrum = constant_spectrum(intensity);
  return l;
}

TEST(SceneEmission, EmissionSamplerIsPowerProportionalWhateverTheNextEventSelection) {
  SceneDescription d;
  d.lights = {point_light({0, 1, 0}, 1.0), point_light({2, 1, 0}, 3.0)};  // powers 1 : 3
  const auto scene = Scene::build(d, LightSelection::uniform);
  ASSERT_EQ(scene->lights().size(), 2u);
  EXPECT_NEAR(scene->light_sampler().probability(0), 0.5f, 1e-6f);
  EXPECT_NEAR(scene->light_sampler().probability(1), 0.5f, 1e-6f);
  const LightSampler& e = scene->emission_sampler();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e.probability(0), 0.25f, 1e-6f);
  EXPECT_NEAR(e.probability(1), 0.75f, 1e-6f);
  EXPECT_EQ(e.sample(0.2f).light, scene->lights()[0]);
  EXPECT_EQ(e.sample(0.3f).light, scene->lights()[1]);
  EXPECT_NEAR(e.sample(0.3f).probability, 0.75f, 1e-6f);
  // The frequency of the first light over many draws: binomial, sigma sqrt(p (1 - p) / n).
  test::TestRandom rng(3);
  const int n = 100000;
  int first = 0;
  for (int i = 0; i < n; ++i) first += e.sample(static_cast<float>(rng.uniform())).index == 0 ? 1 : 0;
  const double p = static_cast<double>(first) / n, sigma = std::sqrt(0.25 * 0.75 / n);
  std::cout << "emission sampler: P(first) " << p << " for 0.25, sigma " << sigma << "\n";
  RecordProperty("first light frequency", std::to_string(p));
  EXPECT_NEAR(p, 0.25, 4.0 * sigma);
  // Built with power selection, both samplers agree.
  const auto power = Scene::build(d, LightSelection::power);
  EXPECT_NEAR(power->light_sampler().probability(0), 0.25f, 1e-6f);
  EXPECT_NEAR(power->emission_sampler().probability(0), 0.25f, 1e-6f);
}

TEST(SceneEmission, BoundsAndTheSphereTheLightsAtInfinityUse) {
  SceneDescription d;
  ShapeDescription rect;
  rect.geometry = Rectangle{{-1.0f, 0.0f, -2.0f}, {3.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 4.0f}};  // x -1..2, z -2..2
  ShapeDescription ball;
  ball.geometry = Sphere{{0.0f, 1.0f, 0.0f}, 0.5f};  // y 0.5..1.5
  d.shapes = {rect, ball};
  LightDescription env;
  env.kind = LightDescription::Kind::environment;
  env.spectrum = constant_spectrum(2.0);
  d.lights = {env};
  const auto scene = Scene::build(d);
  EXPECT_EQ(scene->bounds_min(), glm::vec3(-1.0f, 0.0f, -2.0f));
  EXPECT_EQ(scene->bounds_max(), glm::vec3(2.0f, 1.5f, 2.0f));
  EXPECT_EQ(scene->bounding_centre(), glm::vec3(0.5f, 0.75f, 0.0f));
  const float radius = 0.5f * std::sqrt(3.0f * 3.0f + 1.5f * 1.5f + 4.0f * 4.0f);
  EXPECT_NEAR(scene->bounding_radius(), radius, 1e-6f);
  // The environment counts its power through that sphere: 4 pi^2 r^2 L over the range.
  const double r = scene->bounding_radius();
  EXPECT_NEAR(scene->lights()[0]->radiant_power(), 4.0 * kPi * kPi * r * r * 2.0 * (kLambdaMax - kLambdaMin),
              1e-5 * scene->lights()[0]->radiant_power());
  // Its photons start on the sphere's disks, one radius out.
  test::TestRandom rng(5);
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  for (int i = 0; i < 100; ++i) {
    const glm::vec2 a(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const glm::vec2 b(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const auto s = scene->lights()[0]->sample_le(a, b, lambda);
    ASSERT_TRUE(s);
    const glm::vec3 o = s->origin - scene->bounding_centre();
    EXPECT_NEAR(glm::dot(o, s->direction), -scene->bounding_radius(), 1e-4f * scene->bounding_radius());
    EXPECT_LE(glm::length(o), std::sqrt(2.0f) * scene->bounding_radius() * (1.0f + 1e-5f));
  }
}

TEST(SceneEmission, NoShapesMeansZeroBoxAndUnitSphere) {
  SceneDescription d;
  d.lights = {point_light({0, 0, 0}, 1.0)};
  const auto scene = Scene::build(d);
  EXPECT_EQ(scene->bounds_min(), glm::vec3(0.0f));
  EXPECT_EQ(scene->bounds_max(), glm::vec3(0.0f));
  EXPECT_EQ(scene->bounding_centre(), glm::vec3(0.0f));
  EXPECT_EQ(scene->bounding_radius(), 1.0f);
}

// Photons from the whole scene: a light chosen by emission_sampler(), then
// flux_weight / (choice probability x wavelength pdf). Its mean is the sum of
// the lights' radiant powers, within 4 standard errors. With constant spectra
// and these lights' exact emission sampling every single photon carries that
// total (power-proportional choice), so the spread is rounding only; under
// the uniform choice the scene was built with, they would differ 7-fold.
TEST(SceneEmission, PhotonsCarryTheScenesTotalPower) {
  SceneDescription d;
  ShapeDescription lamp;
  lamp.geometry = Rectangle{{-0.5f, 2.0f, -0.5f}, {1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};  // faces -y
  lamp.emission = constant_spectrum(5.0);
  ShapeDescription floor;
  floor.geometry = Rectangle{{-2.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 4.0f}, {4.0f, 0.0f, 0.0f}};
  d.shapes = {lamp, floor};
  LightDescription env;
  env.kind = LightDescription::Kind::environment;
  env.spectrum = constant_spectrum(0.01);
  d.lights = {point_light({0, 1, 0}, 2.0), env};
  const auto scene = Scene::build(d, LightSelection::uniform);
  ASSERT_EQ(scene->lights().size(), 3u);
  double total = 0.0;
  for (const Light* l : scene->lights()) total += l->radiant_power();
  test::TestRandom rng(17);
  test::MeanEstimator power;
  double worst = 0.0;  // largest relative deviation of one photon from the total
  for (int i = 0; i < 200000; ++i) {
    const auto choice = scene->emission_sampler().sample(static_cast<float>(rng.uniform()));
    const auto lambda = SampledWavelengths::sample_uniform(rng.uniform());
    const glm::vec2 a(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const glm::vec2 b(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const auto s = choice.light->sample_le(a, b, lambda);
    double x = 0.0;
    if (s) {
      const SampledSpectrum w = s->flux_weight();
      for (int k = 0; k < SampledWavelengths::kSize; ++k) x += w[k] / lambda.pdf(k);
      x /= SampledWavelengths::kSize * static_cast<double>(choice.probability);
    }
    power.add(x);
    worst = std::max(worst, std::abs(x - total) / total);
  }
  std::cout << "scene photons: " << power.mean() << " W for " << total << " W, sigma " << power.standard_error()
            << ", worst photon off by " << worst << "\n";
  RecordProperty("scene photon power", std::to_string(power.mean()) + " W for " + std::to_string(total) +
                                           " W, sigma " + std::to_string(power.standard_error()));
  EXPECT_NEAR(power.mean(), total, 4.0 * power.standard_error() + 2e-5 * total);
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace candela
