#include "materials/modified_blinn_phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/diffuse_glossy_test_suite.h"

namespace candela::test {
namespace {

struct ModifiedBlinnPhongCase : CosinePowerCase<ModifiedBlinnPhong, true> {
  static constexpr const char* kName = "modified_blinn_phong";
  static constexpr const char* kDescription = "modified_blinn_phong (reciprocal, energy conserving;";
  static SampledWavelengths lambda() { return SampledWavelengths::sample_uniform(0.19); }
  static constexpr GlossySeeds kSeeds{.chi_square = 3000, .pdf_integral = 3100, .consistency = 3200, .albedo = 3300,
                                      .normal_albedo = 3400, .finiteness = 3700, .reciprocity = 3600,
                                      .albedo_peak = 3500};
  // A spectrally varying pair and a raw parameterisation.
  static std::vector<NamedBsdf> sampling_models() { return exponent_grid({spectral(), raw(0.2, 0.1)}); }
  static constexpr std::array<std::size_t, 3> kPdfIntegralModels{0, 5, 7};
  static constexpr bool kConservesEnergy = true;
};

INSTANTIATE_TYPED_TEST_SUITE_P(ModifiedBlinnPhong, GlossyModel, ModifiedBlinnPhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(ModifiedBlinnPhong, ReciprocalGlossyModel, ModifiedBlinnPhongCase);
INSTANTIATE_TYPED_TEST_SUITE_P(ModifiedBlinnPhong, CosinePowerModel, ModifiedBlinnPhongCase);

const SampledWavelengths kLambda = ModifiedBlinnPhongCase::lambda();

TEST(ModifiedBlinnPhong, PdfIntegralSpectralAndRaw) {
  // Spectral kd, ks: q1 + q2 is the mean of kd + ks over the path's four
  // wavelengths, of which the glossy part above the surface counts.
  double q = 0.0, q_glossy = 0.0;
  for (int k = 0; k < SampledSpectrum::kSize; ++k) {
    const double x = (kLambda[k] - 360.0) / 470.0;
    q += ((0.1 + 0.4 * x) + (0.8 - 0.4 * x)) / SampledSpectrum::kSize;
    q_glossy += (0.8 - 0.4 * x) / SampledSpectrum::kSize;
  }
  const double p10 = 1.0 - std::pow(2.0, -5.5);  // the above-surface part at n = 10
  EXPECT_NEAR(pdf_integral(*ModifiedBlinnPhongCase::spectral().bsdf, incident(0), kLambda, fine_grid()),
              q - (1.0 - p10) * q_glossy, 2e-5);
  // Raw: q2 = A(n) ks.
  EXPECT_NEAR(pdf_integral(*ModifiedBlinnPhongCase::raw(0.2, 0.1).bsdf, incident(0), kLambda, fine_grid()),
              0.2 + ModifiedBlinnPhong::normal_incidence_albedo(10.0) * 0.1 * p10, 2e-5);
}

TEST(ModifiedBlinnPhong, EvalIsTheNormalizedFormula) {
  const glm::vec3 wo = formula_wo(), wi = formula_wi();
  const glm::vec3 h = glm::normalize(wo + wi);
  expect_eval(ModifiedBlinnPhong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0), wo, wi,
              0.25 / std::numbers::pi + 0.5 / ModifiedBlinnPhong::normal_incidence_albedo(7.0) * std::pow(h.z, 7.0),
              kLambda);
  expect_eval(ModifiedBlinnPhong(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false), wo, wi,
              0.25 / std::numbers::pi + 0.5 * std::pow(h.z, 7.0), kLambda);
}

TEST(ModifiedBlinnPhong, NormalisationIsTheExactNormalIncidenceAlbedo) {
  // A(n) against a 2D quadrature of ∫ (N . H)^n cos(wo) dwo (the raw lobe lit
  // from the normal; by reciprocity the albedo seen from the normal).
  EXPECT_NEAR(ModifiedBlinnPhong::normal_incidence_albedo(0.0), std::numbers::pi, 1e-12);
  for (double n : {0.5, 1.0, 10.0, 100.0, 1000.0}) {
    const ModifiedBlinnPhong raw(constant_spectrum(0.0), constant_spectrum(1.0), n, false);
    const double quadrature = forward_albedo(raw, incident(0), kLambda, 0, SphereGrid{200, 4, 8});
    EXPECT_NEAR(ModifiedBlinnPhong::normal_incidence_albedo(n), quadrature, 1e-5 * quadrature) << "n " << n;
    // Its large-n form 8 pi n / ((n + 2)(n + 4)) and the common (n + 8) / (8 pi) approximation of 1 / A.
    if (n >= 100.0) {
      EXPECT_NEAR(ModifiedBlinnPhong::normal_incidence_albedo(n), 8.0 * std::numbers::pi * n / ((n + 2.0) * (n + 4.0)),
                  1e-12);
    }
    if (n >= 10.0) {
      EXPECT_NEAR(ModifiedBlinnPhong::normal_incidence_albedo(n) * (n + 8.0) / (8.0 * std::numbers::pi), 1.0, 0.08);
    }
  }
}

}  // namespace
}  // namespace candela::test
