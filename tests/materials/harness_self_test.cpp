#include <gtest/gtest.h>

#include "materials/bsdf_test_support.h"
#include "materials/hemisphere_sampling.h"
#include "materials/lambert.h"

namespace candela {
namespace {

// The harness itself: Lambert passes the chi-square test, its pdf integrates
// to 1, its albedo is its reflectance, and a deliberately wrong pdf fails.
TEST(BsdfHarness, AcceptsLambertAndRejectsAWrongPdf) {
  const Lambert lambert(constant_spectrum(0.6));
  const auto lambda = SampledWavelengths::sample_uniform(0.3);
  const glm::vec3 wo = glm::normalize(glm::vec3(0.3f, 0.2f, 0.9f));
  const auto r = test::chi_square_test(lambert, wo, lambda, 1);
  EXPECT_GT(r.p_value, test::corrected_significance(2)) << r.detail;
  EXPECT_NEAR(test::pdf_integral(lambert, wo, lambda), 1.0, 1e-3);
  const auto a = test::albedo(lambert, wo, lambda, 0, 2);
  EXPECT_NEAR(a.mean, 0.6, 1e-5);

  // A Lambert whose sample() draws uniformly but whose pdf claims cosine: must be rejected.
  class Wrong final : public Bsdf {
   public:
    SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return {}; }
    float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& l) const override {
      return inner_.pdf(wo, wi, l);
    }
    std::optional<BsdfSample> sample(const glm::vec3&, float, const glm::vec2& u, SampledWavelengths&) const override {
      BsdfSample s;
      s.wi = sample_uniform_hemisphere(u);
      s.pdf = 1.0f;
      return s;
    }
    std::string describe() const override { return "wrong"; }

   private:
    Lambert inner_{constant_spectrum(1.0)};
  } wrong;
  EXPECT_LT(test::chi_square_test(wrong, wo, lambda, 3).p_value, 1e-6);
}

}  // namespace
}  // namespace candela
