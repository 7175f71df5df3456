#include "materials/blinn_phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/diffuse_glossy_test_suite.h"
#include "materials/modified_blinn_phong.h"

namespace candela::test {
namespace {

// ∫_{H+} (N . H)^n dwi seen from the normal: 8 pi (1 - 2^{-(n+2)/2}) / (n + 2).
double normal_albedo_per_course_ks(double n) {
  return 8.0 * std::numbers::pi * (1.0 - std::pow(2.0, -(n + 2.0) / 2.0)) / (n + 2.0);
}

struct BlinnPhongCase : CosinePowerCase<BlinnPhong, true> {
  static constexpr const char* kName = "blinn_phong";
  static constexpr const char* kDescription = "blinn_phong (original; not reciprocal, not energy conserving;";
  static SampledWavelengths lambda() { return SampledWavelengths::sample_uniform(0.83); }
  static constexpr GlossySeeds kSeeds{.chi_square = 2000, .pdf_integral = 2100, .consistency = 2200, .albedo = 2300,
                                      .normal_albedo = 2400, .finiteness = 2800, .reciprocity = 2600,
                                      .forward = 2500, .adjoint = 2700, .albedo_peak = 2408};
  // As Phong's: a raw parameterisation and kd + ks > 1.
  static std::vector<NamedBsdf> sampling_models() {
    return exponent_grid({raw(0.2, 0.05), {"kd 0.6 ks 0.8 n 10", make(0.6, 0.8, 10.0)}});
  }
  static constexpr std::array<std::size_t, 3> kPdfIntegralModels{1, 5, 7};
  static constexpr bool kConservesEnergy = false;
  // Lit along the normal: ks A(1) / (8 pi (1 - 2^{-3/2}) / 3), A the modified model's normal albedo.
  static double forward_albedo_from_normal() {
    return ModifiedBlinnPhong::normal_incidence_albedo(1.0) / normal_albedo_per_course_ks(1.0);
  }
};

INSTANTIATE_TYPED_TEST_SUITE_P(BlinnPhong, GlossyModel, BlinnPhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(BlinnPhong, NonReciprocalGlossyModel, BlinnPhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(BlinnPhong, CosinePowerModel, BlinnPhongCase);

const SampledWavelengths kLambda = BlinnPhongCase::lambda();

TEST(BlinnPhong, PdfIntegralRaw) {
  // Raw: q2 = ks 8 pi (1 - 2^{-(n+2)/2}) / (n + 2), of which 1 - 2^{-(n+1)/2} lies above the surface.
  EXPECT_NEAR(pdf_integral(*BlinnPhongCase::make(0.2, 0.05, 10.0, false), incident(0), kLambda, fine_grid()),
              0.2 + 0.05 * normal_albedo_per_course_ks(10.0) * (1.0 - std::pow(2.0, -5.5)), 2e-5);
}

TEST(BlinnPhong, EvalIsTheCourseFormula) {
  const glm::vec3 wo = formula_wo(), wi = formula_wi();
  const glm::vec3 h = glm::normalize(wo + wi);
  expect_eval(BlinnPhong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0), wo, wi,
              0.25 / std::numbers::pi + 0.5 / normal_albedo_per_course_ks(7.0) * std::pow(h.z, 7.0) / wi.z, kLambda);
  expect_eval(BlinnPhong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false), wo, wi,
              0.25 / std::numbers::pi + 0.5 * std::pow(h.z, 7.0) / wi.z, kLambda);
}

}  // namespace
}  // namespace candela::test
