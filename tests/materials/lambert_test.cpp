#include "materials/lambert.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "materials/hemisphere_sampling.h"
#include "materials/dielectric.h"
#include "materials/mirror.h"
#include "materials/sampled_lambert.h"
#include "materials/sampled_mirror.h"
#include "spectral/tabulated_spectrum.h"
#include "support/test_random.h"

namespace candela {
namespace {

glm::vec3 direction(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

TEST(Lambert, SampleWeightIsTheAlbedoAndPdfMatches) {
  const Lambert bsdf(tabulated_spectrum({360, 830}, {0.2, 0.8}));
  test::TestRandom rng(3);
  for (float theta : {0.0f, 0.7f, 1.5f}) {
    for (float side : {1.0f, -1.0f}) {
      glm::vec3 wo = direction(theta, 0.3f);
      wo.z *= side;
      for (int i = 0; i < 1000; ++i) {
        auto lambda = SampledWavelengths::sample_uniform(rng.uniform());
        const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
        const auto s = bsdf.sample(wo, 0.5f, u, lambda);
        ASSERT_TRUE(s.has_value());
        EXPECT_TRUE(same_hemisphere(wo, s->wi));
        EXPECT_NEAR(s->pdf, bsdf.pdf(wo, s->wi, lambda), 1e-5f * s->pdf);
        const auto w = s->weight();
        for (int k = 0; k < SampledSpectrum::kSize; ++k) {
          const float rho = static_cast<float>(0.2 + 0.6 * (lambda[k] - 360.0) / 470.0);
          EXPECT_NEAR(w[k], rho, 1e-4f);
          EXPECT_NEAR(bsdf.eval(wo, s->wi, lambda)[k], rho / std::numbers::pi_v<float>, 1e-5f);
        }
      }
    }
  }
}

// A BSDF that declares uses_lobe_sample() false lets the path tracer skip drawing u_lobe, so its sample must not
// depend on it: every field is the same for u_lobe 0 and 0.999. A BSDF of two lobes declares true (the glass
// picks reflection or refraction with u_lobe, so the same check finds different directions there).
TEST(Lambert, OneLobeBsdfsIgnoreTheLobeSampleAndSaySo) {
  const Lambert lambert(tabulated_spectrum({360, 830}, {0.2, 0.8}));
  const Mirror mirror(tabulated_spectrum({360, 830}, {0.9, 0.5}));
  const SampledLambert sampled_lambert(SampledSpectrum(0.4f));
  const SampledMirror sampled_mirror(SampledSpectrum(0.7f));
  const Dielectric glass(IndexOfRefraction::constant(1.5));
  test::TestRandom rng(11);
  const auto same_for_any_lobe = [&](const Bsdf& bsdf) {
    for (int i = 0; i < 200; ++i) {
      glm::vec3 wo = direction(static_cast<float>(1.5 * rng.uniform()), static_cast<float>(6.0 * rng.uniform()));
      if (i % 2) wo.z = -wo.z;
      const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
      const SampledWavelengths start = SampledWavelengths::sample_uniform(rng.uniform());
      SampledWavelengths la = start, lb = start;
      const auto a = bsdf.sample(wo, 0.0f, u, la), b = bsdf.sample(wo, 0.999f, u, lb);
      if (a.has_value() != b.has_value()) return false;
      if (!a) continue;
      if (a->wi != b->wi || a->pdf != b->pdf || a->delta != b->delta || !(a->f == b->f)) return false;
    }
    return true;
  };
  for (const Bsdf* bsdf : std::initializer_list<const Bsdf*>{&lambert, &mirror, &sampled_lambert, &sampled_mirror}) {
    SCOPED_TRACE(bsdf->describe());
    EXPECT_FALSE(bsdf->uses_lobe_sample());
    EXPECT_TRUE(same_for_any_lobe(*bsdf));
  }
  EXPECT_TRUE(glass.uses_lobe_sample());
  EXPECT_FALSE(same_for_any_lobe(glass));
}

TEST(Lambert, PdfIntegratesToOneAndIsReciprocal) {
  const Lambert bsdf(constant_spectrum(0.5));
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  // Uniform-sphere Monte Carlo estimate of the integral of pdf: exact value 1.
  test::TestRandom rng(5);
  test::MeanEstimator integral;
  const glm::vec3 wo = direction(0.4f, 1.0f);
  for (int i = 0; i < 200000; ++i) {
    const glm::vec3 wi = sample_uniform_sphere({static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
    integral.add(bsdf.pdf(wo, wi, lambda) / uniform_sphere_pdf());
  }
  EXPECT_LT(std::abs(integral.mean() - 1.0), 4 * integral.standard_error());
  const glm::vec3 a = direction(0.3f, 0.1f), b = direction(1.2f, 2.0f);
  EXPECT_EQ(bsdf.eval(a, b, lambda), bsdf.eval(b, a, lambda));
  EXPECT_TRUE(bsdf.eval(a, -b, lambda).is_black());  // no transmission
}

TEST(Lambert, RejectsNonPhysicalReflectance) {
  EXPECT_THROW(Lambert(constant_spectrum(1.2)), std::invalid_argument);
  EXPECT_THROW(Lambert(constant_spectrum(-0.1)), std::invalid_argument);
}

TEST(Mirror, ReflectsAboutTheNormalWithItsReflectance) {
  const Mirror m(constant_spectrum(0.9));
  auto lambda = SampledWavelengths::sample_uniform(0.1);
  const glm::vec3 wo = glm::normalize(glm::vec3(0.3f, -0.2f, 0.8f));
  const auto s = m.sample(wo, 0.5f, {0.1f, 0.2f}, lambda);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->delta);
  EXPECT_FLOAT_EQ(s->wi.x, -wo.x);
  EXPECT_FLOAT_EQ(s->wi.y, -wo.y);
  EXPECT_FLOAT_EQ(s->wi.z, wo.z);
  for (int k = 0; k < SampledSpectrum::kSize; ++k) EXPECT_NEAR(s->weight()[k], 0.9f, 1e-6f);
  EXPECT_TRUE(m.is_specular());
}

}  // namespace
}  // namespace candela
