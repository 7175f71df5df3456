#include "materials/microfacet_distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>

#include "materials/bsdf_test_support.h"
#include "materials/microfacet_test_support.h"

namespace candela {
namespace {

// Adapters that expose a function of the micro-normal as a "pdf" over the
// sphere, so that the harness's quadrature and chi-square apply to it.
class NormalDensity final : public Bsdf {
 public:
  enum class What { d_cos, visible, sampler };
  NormalDensity(const MicrofacetDistribution& d, What what) : d_(d), what_(what) {}
  SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return {}; }
  float pdf(const glm::vec3& wo, const glm::vec3& wm, const SampledWavelengths&) const override {
    switch (what_) {
      case What::d_cos:
        return d_.d(wm) * std::max(0.0f, wm.z);
      case What::visible:
        return d_.visible_d(wo, wm);
      case What::sampler:
        return d_.pdf_wm(wo, wm);
    }
    return 0.0f;
  }
  std::optional<BsdfSample> sample(const glm::vec3& wo, float, const glm::vec2& u, SampledWavelengths&) const override {
    BsdfSample s;
    s.wi = d_.sample_wm(wo, u);
    s.pdf = d_.pdf_wm(wo, s.wi);
    if (!(s.pdf > 0.0f)) return std::nullopt;
    return s;
  }
  std::string describe() const override { return d_.describe(); }

 private:
  const MicrofacetDistribution& d_;
  What what_;
};

// Grids for the micro-normal densities: the normals' lobe is half as wide as
// the reflected one, around the pole.
test::SphereGrid normal_grid(float alpha) {
  if (alpha < 0.1f) return {1000, 16, 4};
  return {100, 48, 6};
}

TEST(MicrofacetDistribution, NormalisedAndVisibleNormalsIntegrateToOne) {
  // integral of D(m) cos(theta_m) dm = 1 (the projected micro-area equals the
  // macro-area) and integral of D_wo(m) dm = 1 (the weak white furnace test,
  // Heitz 2014), for both distributions over the grid.
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  double worst = 0.0;
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : test::kGridAlphas) {
      const MicrofacetDistribution d(type, alpha);
      const test::SphereGrid g = normal_grid(alpha);
      const double norm = test::pdf_integral(NormalDensity(d, NormalDensity::What::d_cos), {0, 0, 1}, lambda, g);
      EXPECT_NEAR(norm, 1.0, 1e-4) << d.describe();
      worst = std::max(worst, std::abs(norm - 1.0));
      for (float angle : test::kGridAnglesDeg) {
        const glm::vec3 wo = test::incident(angle);
        const double v = test::pdf_integral(NormalDensity(d, NormalDensity::What::visible), wo, lambda, g);
        EXPECT_NEAR(v, 1.0, 1e-3) << d.describe() << " at " << angle;
        worst = std::max(worst, std::abs(v - 1.0));
      }
    }
  std::cout << "[ figures  ] microfacet normalisation / weak white furnace: largest |integral - 1| " << worst << "\n";
}

TEST(MicrofacetDistribution, SampledNormalsFollowTheirPdf) {
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  const int tests =
      static_cast<int>(std::size(test::kGridTypes) * std::size(test::kGridAlphas) * std::size(test::kGridAnglesDeg));
  std::uint64_t seed = 50;
  double min_p = 1.0;
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : test::kGridAlphas)
      for (float angle : test::kGridAnglesDeg) {
        const MicrofacetDistribution d(type, alpha);
        const NormalDensity sampler(d, NormalDensity::What::sampler);
        const auto r =
            test::chi_square_test(sampler, test::incident(angle), lambda, seed++, 100000, normal_grid(alpha));
        EXPECT_GT(r.p_value, test::corrected_significance(tests))
            << d.describe() << " at " << angle << ": " << r.detail;
        min_p = std::min(min_p, r.p_value);
      }
  std::cout << "[ figures  ] micro-normal sampling: smallest p " << min_p << " of " << tests << "\n";
}

TEST(MicrofacetDistribution, SmithFunctionsAreBoundedAndExactAtTheNormal) {
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : {1e-4f, 0.05f, 0.3f, 1.0f}) {
      const MicrofacetDistribution d(type, alpha);
      EXPECT_EQ(d.smith_lambda({0, 0, 1}), 0.0);
      EXPECT_FLOAT_EQ(d.g1({0, 0, 1}), 1.0f);
      float previous = 1.0f;
      for (float z : {0.99f, 0.9f, 0.5f, 0.1f, 1e-3f, 1e-6f, 0.0f}) {
        const glm::vec3 w(std::sqrt(1.0f - z * z), 0.0f, z);
        const float g = d.g1(w);
        EXPECT_TRUE(std::isfinite(g));
        EXPECT_GE(g, 0.0f);
        EXPECT_LE(g, previous);  // masking grows toward grazing
        previous = g;
        EXPECT_LE(d.g2(w, {0, 0, 1}), g + 1e-7f);
        EXPECT_TRUE(std::isfinite(d.d(w)));
        EXPECT_GE(d.d(w), 0.0f);
      }
      EXPECT_EQ(d.g1({1, 0, 0}), 0.0f);
    }
}

TEST(MicrofacetDistribution, FiniteAtTinyAlphaAndGrazingViews) {
  test::TestRandom rng(7);
  for (MicrofacetType type : test::kGridTypes)
    for (float alpha : {1e-4f, 1.0f}) {
      const MicrofacetDistribution d(type, alpha);
      EXPECT_TRUE(std::isfinite(d.d({0, 0, 1})));
      EXPECT_GT(d.d({0, 0, 1}), 0.0f);
      for (float z : {1e-7f, 1e-4f, 0.3f, 1.0f}) {
        const glm::vec3 wo = glm::normalize(glm::vec3(std::sqrt(1.0f - z * z), 0.0f, z));
        for (int i = 0; i < 1000; ++i) {
          const glm::vec3 m = d.sample_wm(wo, {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())});
          ASSERT_TRUE(std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.z));
          ASSERT_NEAR(glm::length(m), 1.0f, 1e-5f);
          ASSERT_GT(m.z, 0.0f);
          const float p = d.pdf_wm(wo, m);
          ASSERT_TRUE(std::isfinite(p) && p >= 0.0f);
        }
      }
    }
}

TEST(MicrofacetDistribution, AlphaValidationAndRoughnessMapping) {
  for (float alpha : {0.0f, -1.0f, 1.01f, std::nanf(""), INFINITY}) {
    try {
      MicrofacetDistribution(MicrofacetType::ggx, alpha, "test model");
      ADD_FAILURE() << alpha;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("test model"), std::string::npos);
      EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos);
    }
  }
  EXPECT_EQ(MicrofacetDistribution(MicrofacetType::beckmann, 1e-7f).alpha(), MicrofacetDistribution::kMinAlpha);
  EXPECT_EQ(MicrofacetDistribution(MicrofacetType::beckmann, 1.0f).alpha(), 1.0f);
  EXPECT_FLOAT_EQ(MicrofacetDistribution::alpha_from_roughness(0.5f), 0.25f);
  EXPECT_FLOAT_EQ(MicrofacetDistribution::alpha_from_roughness(1.0f), 1.0f);
  EXPECT_THROW(MicrofacetDistribution::alpha_from_roughness(0.0f), std::invalid_argument);
  EXPECT_THROW(MicrofacetDistribution::alpha_from_roughness(1.5f), std::invalid_argument);
  EXPECT_EQ(microfacet_type_from_name("ggx"), MicrofacetType::ggx);
  EXPECT_EQ(microfacet_type_from_name("trowbridge-reitz"), MicrofacetType::ggx);
  EXPECT_EQ(microfacet_type_from_name("beckmann"), MicrofacetType::beckmann);
  EXPECT_THROW(microfacet_type_from_name("phong"), std::invalid_argument);
}

}  // namespace
}  // namespace candela
