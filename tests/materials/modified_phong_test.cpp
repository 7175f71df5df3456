#include "materials/modified_phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/diffuse_glossy_test_suite.h"

namespace candela::test {
namespace {

struct ModifiedPhongCase : CosinePowerCase<ModifiedPhong, false> {
  static constexpr const char* kName = "modified_phong";
  static constexpr const char* kDescription = "modified_phong (reciprocal, energy conserving;";
  static SampledWavelengths lambda() { return SampledWavelengths::sample_uniform(0.37); }
  static constexpr GlossySeeds kSeeds{.chi_square = 100, .pdf_integral = 200, .consistency = 300, .albedo = 400,
                                      .normal_albedo = 500, .finiteness = 800, .reciprocity = 700,
                                      .albedo_peak = 600};
  // A spectrally varying pair and a raw parameterisation.
  static std::vector<NamedBsdf> sampling_models() { return exponent_grid({spectral(), raw(0.2, 0.5)}); }
  static constexpr std::array<std::size_t, 3> kPdfIntegralModels{0, 5, 7};
  static constexpr bool kConservesEnergy = true;
};

INSTANTIATE_TYPED_TEST_SUITE_P(ModifiedPhong, GlossyModel, ModifiedPhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(ModifiedPhong, ReciprocalGlossyModel, ModifiedPhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(ModifiedPhong, CosinePowerModel, ModifiedPhongCase);

const SampledWavelengths kLambda = ModifiedPhongCase::lambda();

TEST(ModifiedPhong, PdfIntegralSpectralAndRaw) {
  // Spectral kd, ks: q1 + q2 is the mean of kd + ks over the path's four wavelengths.
  double q = 0.0;
  for (int k = 0; k < SampledSpectrum::kSize; ++k) {
    const double x = (kLambda[k] - 360.0) / 470.0;
    q += ((0.1 + 0.4 * x) + (0.8 - 0.4 * x)) / SampledSpectrum::kSize;
  }
  EXPECT_NEAR(pdf_integral(*ModifiedPhongCase::spectral().bsdf, incident(0), kLambda, fine_grid()), q, 5e-4);
  // Raw: q2 = 2 pi ks / (n + 2) (the course's q2).
  EXPECT_NEAR(pdf_integral(*ModifiedPhongCase::raw(0.2, 0.5).bsdf, incident(0), kLambda, fine_grid()),
              0.2 + 2.0 * std::numbers::pi * 0.5 / 12.0, 5e-4);
}

TEST(ModifiedPhong, EvalIsTheNormalizedFormula) {
  const glm::vec3 wo = formula_wo(), wi = formula_wi();
  const double c = wo.z * wi.z - wo.x * wi.x - wo.y * wi.y;  // cos(wi, mirror of wo)
  expect_eval(ModifiedPhong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0), wo, wi,
              0.25 / std::numbers::pi + 0.5 * 9.0 / (2.0 * std::numbers::pi) * std::pow(c, 7.0), kLambda);
  // Raw: the course's k_s itself.
  expect_eval(ModifiedPhong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false), wo, wi,
              0.25 / std::numbers::pi + 0.5 * std::pow(c, 7.0), kLambda);
}

}  // namespace
}  // namespace candela::test
