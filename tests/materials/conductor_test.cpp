#include "materials/conductor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>

#include "materials/bsdf_test_support.h"
#include "materials/fresnel.h"
#include "materials/hemisphere_sampling.h"
#include "materials/metal_data.h"
#include "materials/microfacet_test_support.h"

namespace candela {
namespace {

// A conductor with F ~ 1 everywhere (k -> infinity): what a rough interface
// loses is then only the single-scattering masking loss.
ComplexIor perfect_conductor() { return {constant_spectrum(1.0), constant_spectrum(1e4)}; }

TEST(Conductor, SmoothReflectsWithTheFresnelReflectanceOfItsMetal) {
  for (const char* name : {"Au", "Ag", "Cu", "Al"}) {
    const ComplexIor m = *metal_ior(name);
    const Conductor c(m);
    EXPECT_TRUE(c.is_specular());
    for (float angle : {0.0f, 30.0f, 60.0f, 85.0f}) {
      for (float side : {1.0f, -1.0f}) {
        glm::vec3 wo = test::incident(angle);
        wo.z *= side;
        auto lambda = SampledWavelengths::sample_uniform(0.4);
        const auto s = c.sample(wo, 0.5f, {0.5f, 0.5f}, lambda);
        ASSERT_TRUE(s.has_value());
        EXPECT_TRUE(s->delta);
        EXPECT_FALSE(s->wavelength_dependent);
        EXPECT_FLOAT_EQ(s->wi.x, -wo.x);
        EXPECT_FLOAT_EQ(s->wi.y, -wo.y);
        EXPECT_FLOAT_EQ(s->wi.z, wo.z);
        for (int k = 0; k < SampledSpectrum::kSize; ++k) {
          const float f = fresnel_conductor(std::abs(wo.z), static_cast<float>(m.eta(lambda[k])),
                                            static_cast<float>(m.k(lambda[k])));
          EXPECT_NEAR(s->weight()[k], f, 1e-5f);
          EXPECT_GT(f, 0.0f);
          EXPECT_LE(f, 1.0f);
        }
        EXPECT_TRUE(c.eval(wo, s->wi, lambda).is_black());
        EXPECT_EQ(c.pdf(wo, s->wi, lambda), 0.0f);
      }
    }
  }
}

TEST(Conductor, RoughSampleMatchesPdfOverTheGrid) {
  const ComplexIor au = *metal_ior("Au");
  test::chi_square_grid(
      "conductor (Au)", [&](MicrofacetType t, float a) { return Conductor(au, t, a); }, 200);
}

TEST(Conductor, RoughAlbedoAtMostOne) {
  std::uint64_t seed = 400;
  for (const char* name : {"Au", "Ag", "Cu", "Al"}) {
    const ComplexIor m = *metal_ior(name);
    const std::string label = std::string("conductor (") + name + ")";
    EXPECT_LE(test::albedo_grid(
                  label.c_str(), [&](MicrofacetType t, float a) { return Conductor(m, t, a); }, seed, false),
              1.0);
    seed += 100;
  }
}

TEST(Conductor, PerfectConductorLosesOnlyToMasking) {
  // F ~ 1: the albedo is <= 1, close to 1 for a nearly smooth surface and,
  // away from grazing, falls with roughness (single scattering loses what
  // masking removes).
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  std::uint64_t seed = 900;
  for (MicrofacetType type : test::kGridTypes)
    for (float angle : test::kGridAnglesDeg) {
      double previous = 2.0;
      for (float alpha : test::kGridAlphas) {
        const Conductor c(perfect_conductor(), type, alpha);
        const auto a = test::albedo(c, test::incident(angle), lambda, 0, seed++, 20000);
        EXPECT_LE(a.mean, 1.0 + 4.0 * a.standard_error) << c.describe() << " at " << angle;
        // Up to 60 degrees the single-scattering albedo falls with roughness. Not at
        // grazing incidence: there masking of the view dominates and rougher
        // surfaces turn more light upwards (Beckmann at 85 degrees, by quadrature of
        // D G2 / (4 cos_o): 0.947 at alpha 0.3, 0.959 at alpha 1).
        if (angle <= 60.0f) {
          EXPECT_LT(a.mean, previous + 4.0 * a.standard_error) << c.describe() << " at " << angle;
        }
        if (alpha == 0.05f && angle <= 60.0f) {
          EXPECT_GT(a.mean, 0.97) << c.describe() << " at " << angle;
        }
        if (alpha == 1.0f && angle == 0.0f) {
          std::cout << "[ figures  ] perfect conductor, " << microfacet_type_name(type)
                    << " alpha 1, normal incidence: albedo " << a.mean << " +- " << a.standard_error << "\n";
          // GGX at alpha 1 has D = 1 / pi and, at normal incidence, G2 = 2 cos_i / (1 + cos_i), so
          // E = integral of D G2 / (4 cos_i) cos_i dw_i = integral_0^1 mu / (1 + mu) dmu = 1 - ln 2.
          if (type == MicrofacetType::ggx) {
            EXPECT_NEAR(a.mean, 1.0 - std::log(2.0), 4.0 * a.standard_error);
          }
        }
        previous = a.mean;
      }
    }
}

TEST(Conductor, RoughApproachesSmoothAsAlphaVanishes) {
  const ComplexIor au = *metal_ior("Au");
  for (MicrofacetType type : test::kGridTypes) {
    const Conductor rough(au, type, 1e-4f);
    EXPECT_FALSE(rough.is_specular());
    for (float angle : {0.0f, 30.0f, 60.0f}) {
      const glm::vec3 wo = test::incident(angle);
      auto lambda = SampledWavelengths::sample_uniform(0.3);
      const auto s = rough.sample(wo, 0.5f, {0.6f, 0.1f}, lambda);
      ASSERT_TRUE(s.has_value());
      for (int k = 0; k < SampledSpectrum::kSize; ++k) {
        const float f =
            fresnel_conductor(wo.z, static_cast<float>(au.eta(lambda[k])), static_cast<float>(au.k(lambda[k])));
        EXPECT_NEAR(s->weight()[k], f, 2e-3f) << angle;
      }
    }
  }
}

TEST(Conductor, RoughIsReciprocal) {
  test::TestRandom rng(21);
  const auto lambda = SampledWavelengths::sample_uniform(0.15);
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : test::kGridAlphas) {
      const Conductor c(*metal_ior("Ag"), type, alpha);
      for (int i = 0; i < 2000; ++i) {
        const glm::vec3 a =
            sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
        glm::vec3 b = sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
        if (a.z * b.z < 0.0f) b.z = -b.z;
        const SampledSpectrum fab = c.eval(a, b, lambda), fba = c.eval(b, a, lambda);
        for (int k = 0; k < SampledSpectrum::kSize; ++k) ASSERT_NEAR(fab[k], fba[k], 1e-4f * fab[k] + 1e-7f);
        EXPECT_TRUE(c.eval(a, -b, lambda).is_black());
      }
    }
}

TEST(Conductor, FiniteAndNonNegativeAtGrazingAngles) {
  test::TestRandom rng(23);
  const auto lambda0 = SampledWavelengths::sample_uniform(0.9);
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : {1e-4f, 1.0f}) {
      const Conductor c(*metal_ior("Al"), type, alpha);
      for (float z : {1e-7f, 1e-5f, 1e-3f, -1e-6f}) {
        const glm::vec3 wo = glm::normalize(glm::vec3(std::sqrt(1.0f - z * z), 0.0f, z));
        for (int i = 0; i < 2000; ++i) {
          auto lambda = lambda0;
          const auto s =
              c.sample(wo, 0.5f, {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())}, lambda);
          if (s) {
            ASSERT_TRUE(s->weight().is_finite() && s->weight().min_value() >= 0.0f) << alpha << " " << z;
            ASSERT_TRUE(std::isfinite(s->pdf) && s->pdf > 0.0f);
          }
          const glm::vec3 wi =
              sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
          const SampledSpectrum f = c.eval(wo, wi, lambda0);
          ASSERT_TRUE(f.is_finite() && f.min_value() >= 0.0f);
          ASSERT_TRUE(std::isfinite(c.pdf(wo, wi, lambda0)));
        }
      }
    }
  // The smooth conductor at grazing incidence, and Fresnel in [0, 1] as k grows without bound.
  const Conductor smooth(*metal_ior("Au"));
  auto lambda = lambda0;
  const auto s = smooth.sample(glm::normalize(glm::vec3(1.0f, 0.0f, 1e-6f)), 0.5f, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->weight().is_finite());
  for (float k : {1.0f, 10.0f, 1e3f, 1e6f, 1e12f})
    for (float c : {0.0f, 1e-6f, 0.5f, 1.0f}) {
      const float f = fresnel_conductor(c, 0.2f, k);
      EXPECT_GE(f, 0.0f);
      EXPECT_LE(f, 1.0f);
    }
  EXPECT_NEAR(fresnel_conductor(1.0f, 1.0f, 1e6f), 1.0f, 1e-6f);
}

TEST(Conductor, RejectsInvalidParameters) {
  const auto expect_message = [](auto&& make, const char* a, const char* b) {
    try {
      make();
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(a), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(b), std::string::npos) << e.what();
    }
  };
  expect_message([] { Conductor({constant_spectrum(-0.5), constant_spectrum(2.0)}); }, "conductor", "eta");
  expect_message([] { Conductor({constant_spectrum(0.5), constant_spectrum(-2.0)}); }, "conductor", "k");
  expect_message([] { Conductor({constant_spectrum(0.0), constant_spectrum(2.0)}); }, "conductor", "eta");
  expect_message([] { Conductor(*metal_ior("Au"), MicrofacetType::ggx, 0.0f); }, "conductor", "alpha");
  expect_message([] { Conductor(*metal_ior("Au"), MicrofacetType::beckmann, 2.0f); }, "conductor", "alpha");
}

}  // namespace
}  // namespace candela
