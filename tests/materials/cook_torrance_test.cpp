#include "materials/cook_torrance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>

#include "materials/bsdf_test_support.h"
#include "materials/fresnel.h"
#include "materials/hemisphere_sampling.h"
#include "materials/metal_data.h"
#include "materials/microfacet_test_support.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

CookTorrance plastic(MicrofacetType type, float alpha, double kd = 0.5) {
  return CookTorrance(type, alpha, IndexOfRefraction::constant(1.5), constant_spectrum(kd));
}

TEST(CookTorrance, SampleMatchesPdfOverTheGrid) {
  test::chi_square_grid(
      "cook-torrance (n 1.5, kd 0.5)", [](MicrofacetType t, float a) { return plastic(t, a); }, 100);
}

TEST(CookTorrance, AlbedoAtMostOneWithAWhiteBase) {
  // kd = 1 is the hardest case for the Fresnel-weighted split; the first
  // family also checks the sampled albedo against a quadrature of f |cos|.
  EXPECT_LE(test::albedo_grid(
                "cook-torrance (n 1.5, kd 1)", [](MicrofacetType t, float a) { return plastic(t, a, 1.0); }, 500, true),
            1.0);
  EXPECT_LE(test::albedo_grid(
                "cook-torrance (n 2.4, kd 1)",
                [](MicrofacetType t, float a) {
                  return CookTorrance(t, a, IndexOfRefraction::constant(2.4), constant_spectrum(1.0));
                },
                700, false, 10000),
            1.0);
  EXPECT_LE(
      test::albedo_grid(
          "cook-torrance (BK7 dispersive, kd 1)",
          [](MicrofacetType t, float a) { return CookTorrance(t, a, *named_glass("BK7"), constant_spectrum(1.0)); },
          900, false, 10000),
      1.0);
  EXPECT_LE(test::albedo_grid(
                "cook-torrance (Cu, kd 1)",
                [](MicrofacetType t, float a) { return CookTorrance(t, a, *metal_ior("Cu"), constant_spectrum(1.0)); },
                1100, false, 10000),
            1.0);
}

TEST(CookTorrance, SmoothLimitReflectsTheFresnelReflectance) {
  // At alpha 1e-4 and no base, the weight of every sample is F(cos theta_o)
  // (G2 / G1 -> 1 and wo.h -> cos theta_o).
  for (MicrofacetType type : test::kGridTypes) {
    const CookTorrance ct(type, 1e-4f, IndexOfRefraction::constant(1.5));
    for (float angle : {0.0f, 30.0f, 60.0f}) {
      const glm::vec3 wo = test::incident(angle);
      auto lambda = SampledWavelengths::sample_uniform(0.2);
      const auto s = ct.sample(wo, 0.5f, {0.3f, 0.8f}, lambda);
      ASSERT_TRUE(s.has_value());
      EXPECT_NEAR(s->weight()[0], fresnel_dielectric(wo.z, 1.5f), 2e-3f) << angle;
      EXPECT_NEAR(glm::dot(s->wi, glm::vec3(-wo.x, -wo.y, wo.z)), 1.0f, 1e-6f);
    }
  }
}

TEST(CookTorrance, IsReciprocal) {
  test::TestRandom rng(11);
  const auto lambda = SampledWavelengths::sample_uniform(0.45);
  double worst = 0.0;
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : test::kGridAlphas) {
      const CookTorrance ct(type, alpha, *named_glass("BK7"), constant_spectrum(0.7));
      const CookTorrance metal(type, alpha, *metal_ior("Au"), constant_spectrum(0.3));
      for (int i = 0; i < 2000; ++i) {
        glm::vec3 a = sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
        glm::vec3 b = sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
        if (a.z * b.z < 0.0f) b.z = -b.z;
        for (const CookTorrance* m : {&ct, &metal}) {
          const SampledSpectrum fab = m->eval(a, b, lambda), fba = m->eval(b, a, lambda);
          for (int k = 0; k < SampledSpectrum::kSize; ++k) {
            ASSERT_NEAR(fab[k], fba[k], 1e-4f * fab[k] + 1e-7f) << m->describe();
            if (fab[k] > 0.0f) worst = std::max(worst, std::abs(static_cast<double>(fab[k]) - fba[k]) / fab[k]);
          }
        }
      }
    }
  std::cout << "[ figures  ] cook-torrance reciprocity: largest relative |f(a,b) - f(b,a)| " << worst << "\n";
}

TEST(CookTorrance, FiniteAndNonNegativeAtGrazingAngles) {
  const auto lambda0 = SampledWavelengths::sample_uniform(0.8);
  test::TestRandom rng(13);
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : {1e-4f, 1.0f}) {
      const CookTorrance ct(type, alpha, IndexOfRefraction::constant(1.5), constant_spectrum(0.5));
      for (float z : {1e-7f, 1e-5f, 1e-3f, 0.05f, -1e-6f}) {
        const glm::vec3 wo = glm::normalize(glm::vec3(std::sqrt(1.0f - z * z), 0.0f, z));
        for (int i = 0; i < 2000; ++i) {
          auto lambda = lambda0;
          const auto s = ct.sample(wo, static_cast<float>(rng.uniform()),
                                   {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())}, lambda);
          if (s) {
            ASSERT_TRUE(s->f.is_finite() && s->f.min_value() >= 0.0f) << alpha << " " << z;
            ASSERT_TRUE(std::isfinite(s->pdf) && s->pdf > 0.0f);
            ASSERT_TRUE(s->weight().is_finite() && s->weight().min_value() >= 0.0f);
          }
          glm::vec3 wi = sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
          if (i % 4 == 0) wi = glm::normalize(glm::vec3(-wo.x, 0.01f, wo.z));  // near the mirror direction
          const SampledSpectrum f = ct.eval(wo, wi, lambda0);
          ASSERT_TRUE(f.is_finite() && f.min_value() >= 0.0f);
          const float p = ct.pdf(wo, wi, lambda0);
          ASSERT_TRUE(std::isfinite(p) && p >= 0.0f);
        }
      }
      EXPECT_TRUE(ct.eval({1, 0, 0}, {0, 0, 1}, lambda0).is_black());
      auto lambda = lambda0;
      EXPECT_FALSE(ct.sample({1, 0, 0}, 0.5f, {0.5f, 0.5f}, lambda).has_value());
    }
}

TEST(CookTorrance, RejectsInvalidParameters) {
  const auto ior = IndexOfRefraction::constant(1.5);
  for (float alpha : {0.0f, -0.1f, 1.5f, std::nanf("")}) {
    try {
      CookTorrance(MicrofacetType::ggx, alpha, ior);
      ADD_FAILURE() << "alpha " << alpha << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("cook-torrance"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
    }
  }
  try {
    CookTorrance(MicrofacetType::beckmann, 0.3f, ior, constant_spectrum(1.2));
    ADD_FAILURE() << "kd 1.2 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cook-torrance kd"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CookTorrance(MicrofacetType::ggx, 0.3f, ior, constant_spectrum(-0.1)), std::invalid_argument);
  EXPECT_THROW(CookTorrance(MicrofacetType::ggx, 0.3f, ComplexIor{constant_spectrum(-1.0), constant_spectrum(2.0)}),
               std::invalid_argument);
  EXPECT_NO_THROW(CookTorrance(MicrofacetType::ggx, 1e-6f, ior));  // raised to kMinAlpha
}

}  // namespace
}  // namespace candela
