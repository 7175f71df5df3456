#include "materials/phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/diffuse_glossy_test_suite.h"

namespace candela::test {
namespace {

struct PhongCase : CosinePowerCase<Phong, false> {
  static constexpr const char* kName = "phong";
  static constexpr const char* kDescription = "phong (original; not reciprocal, not energy conserving;";
  static SampledWavelengths lambda() { return SampledWavelengths::sample_uniform(0.61); }
  static constexpr GlossySeeds kSeeds{.chi_square = 1000, .pdf_integral = 1100, .consistency = 1200, .albedo = 1300,
                                      .normal_albedo = 1400, .finiteness = 1800, .reciprocity = 1600,
                                      .forward = 1500, .adjoint = 1700, .albedo_peak = 1900};
  // A raw parameterisation and kd + ks > 1 (allowed: the lobe probabilities are scaled to sum to 1).
  static std::vector<NamedBsdf> sampling_models() {
    return exponent_grid({raw(0.2, 0.05), {"kd 0.6 ks 0.8 n 10", make(0.6, 0.8, 10.0)}});
  }
  static constexpr std::array<std::size_t, 3> kPdfIntegralModels{1, 5, 7};
  static constexpr bool kConservesEnergy = false;
  // Lit along the normal, the reflected fraction at n = 1 is (n + 1) / (n + 2).
  static double forward_albedo_from_normal() { return 2.0 / 3.0; }
};

INSTANTIATE_TYPED_TEST_SUITE_P(Phong, GlossyModel, PhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(Phong, NonReciprocalGlossyModel, PhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(Phong, CosinePowerModel, PhongCase);

const SampledWavelengths kLambda = PhongCase::lambda();

TEST(Phong, PdfIntegralWithoutAbsorptionAndRaw) {
  // kd + ks = 1.4: q1 = 0.6 / 1.4, q2 = 0.8 / 1.4, nothing absorbed at normal incidence.
  EXPECT_NEAR(pdf_integral(*PhongCase::make(0.6, 0.8, 10.0), incident(0), kLambda, fine_grid()), 1.0, 2e-5);
  // Raw: q2 = ks 2 pi / (n + 1).
  EXPECT_NEAR(pdf_integral(*PhongCase::make(0.2, 0.05, 10.0, false), incident(0), kLambda, fine_grid()),
              0.2 + 0.05 * 2.0 * std::numbers::pi / 11.0, 2e-5);
}

TEST(Phong, EvalIsTheCourseFormula) {
  const glm::vec3 wo = formula_wo(), wi = formula_wi();
  const double r_dot_wo = wi.z * wo.z - wi.x * wo.x - wi.y * wo.y;  // R = 2 (N . wi) N - wi
  expect_eval(Phong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0), wo, wi,
              0.25 / std::numbers::pi + 0.5 * 8.0 / (2.0 * std::numbers::pi) * std::pow(r_dot_wo, 7.0) / wi.z, kLambda);
  expect_eval(Phong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false), wo, wi,
              0.25 / std::numbers::pi + 0.5 * std::pow(r_dot_wo, 7.0) / wi.z, kLambda);
}

TEST(Phong, FiniteAtExactlyGrazingIncidence) {
  // The 1 / (N . Ψ) guard: finite at cos = 1e-7 (GlossyModel.FiniteAndNonNegativeAtExtremes)
  // and at exactly 0 (same side).
  const auto bsdf = PhongCase::make(0.0, 1.0, 1.0);
  const glm::vec3 wo = incident(45), wi(0.70710677f, 0.70710677f, 1e-30f);
  EXPECT_TRUE(bsdf->eval(wo, wi, kLambda).is_finite());
}

}  // namespace
}  // namespace candela::test
