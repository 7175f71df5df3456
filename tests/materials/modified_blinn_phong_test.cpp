#include "materials/modified_blinn_phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/glossy_test_support.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

using test::NamedBsdf;

std::shared_ptr<const Bsdf> make(double kd, double ks, double n, bool normalized = true) {
  return std::make_shared<ModifiedBlinnPhong>(constant_spectrum(kd), constant_spectrum(ks), n, normalized);
}

// n in {1, 10, 100} with a diffuse + glossy mix and a pure glossy lobe, a
// spectrally varying pair and a raw parameterisation.
std::vector<NamedBsdf> sampling_models() {
  std::vector<NamedBsdf> m;
  for (double n : {1.0, 10.0, 100.0}) {
    m.push_back({"kd 0.3 ks 0.6 n " + std::to_string(n), make(0.3, 0.6, n)});
    m.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
  }
  m.push_back(
      {"spectral kd/ks n 10", std::make_shared<ModifiedBlinnPhong>(tabulated_spectrum({360, 830}, {0.1, 0.5}),
                                                                   tabulated_spectrum({360, 830}, {0.8, 0.4}), 10.0)});
  m.push_back({"raw kd 0.2 ks 0.1 n 10", make(0.2, 0.1, 10.0, false)});
  return m;
}

const SampledWavelengths kLambda = SampledWavelengths::sample_uniform(0.19);

TEST(ModifiedBlinnPhong, SamplingMatchesPdf) {
  // test::grazing_grid() at 85 degrees, where the reflected lobe is thin in azimuth.
  test::chi_square_family(sampling_models(), test::standard_incidences(), kLambda, 3000, 100000,
                          test::chi_square_grid(), test::grazing_grid());
}

TEST(ModifiedBlinnPhong, PdfIntegratesToTheNonAbsorbedFraction) {
  const auto models = sampling_models();
  // Against the fraction of sample() calls that return a direction (100k
  // samples per case; the quadrature error of fine_grid() is below 5e-4).
  test::pdf_integral_family({models[0], models[5], models[7]}, test::standard_incidences(), kLambda, 3100, 5e-4,
                            test::fine_grid(), test::grazing_grid());
  // From the normal, H beyond 45 degrees reflects below the surface:
  // q1 + q2 (1 - 2^{-(n+1)/2}) exactly (agreement to 2e-5, the quadrature error).
  for (double n : {1.0, 10.0, 100.0})
    for (bool lower : {false, true})
      EXPECT_NEAR(test::pdf_integral(*make(0.3, 0.6, n), test::incident(0, lower), kLambda, test::fine_grid()),
                  0.3 + 0.6 * (1.0 - std::pow(2.0, -(n + 1.0) / 2.0)), 2e-5)
          << "n " << n;
  // Spectral kd, ks: q1 + q2 is the mean of kd + ks over the path's four wavelengths.
  double q = 0.0, q_glossy = 0.0;
  for (int k = 0; k < SampledSpectrum::kSize; ++k) {
    const double x = (kLambda[k] - 360.0) / 470.0;
    q += ((0.1 + 0.4 * x) + (0.8 - 0.4 * x)) / SampledSpectrum::kSize;
    q_glossy += (0.8 - 0.4 * x) / SampledSpectrum::kSize;
  }
  const double p10 = 1.0 - std::pow(2.0, -5.5);  // the above-surface part at n = 10
  EXPECT_NEAR(test::pdf_integral(*models[6].bsdf, test::incident(0), kLambda, test::fine_grid()),
              q - (1.0 - p10) * q_glossy, 2e-5);
  // Raw: q2 = A(n) ks.
  EXPECT_NEAR(test::pdf_integral(*models[7].bsdf, test::incident(0), kLambda, test::fine_grid()),
              0.2 + ModifiedBlinnPhong::normal_incidence_albedo(10.0) * 0.1 * p10, 2e-5);
}

TEST(ModifiedBlinnPhong, SampleWeightIsEvalCosOverPdf) {
  test::sample_consistency_family(sampling_models(), test::standard_incidences(), kLambda, 3200);
}

TEST(ModifiedBlinnPhong, EvalIsTheNormalizedFormula) {
  const ModifiedBlinnPhong bsdf(constant_spectrum(0.25), constant_spectrum(0.5), 7.0);
  const glm::vec3 wo = test::incident(40), wi = test::incident(25, false, 0.4 + std::numbers::pi + 0.2);
  const glm::vec3 h = glm::normalize(wo + wi);
  const double expected =
      0.25 / std::numbers::pi + 0.5 / ModifiedBlinnPhong::normal_incidence_albedo(7.0) * std::pow(h.z, 7.0);
  EXPECT_NEAR(bsdf.eval(wo, wi, kLambda)[0], expected, 1e-6 * expected);
  const glm::vec3 wo_b{wo.x, wo.y, -wo.z}, wi_b{wi.x, wi.y, -wi.z};
  EXPECT_NEAR(bsdf.eval(wo_b, wi_b, kLambda)[0], expected, 1e-6 * expected);
  EXPECT_TRUE(bsdf.eval(wo, wi_b, kLambda).is_black());
  EXPECT_EQ(bsdf.pdf(wo, wi_b, kLambda), 0.0f);
  const ModifiedBlinnPhong raw(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false);
  const double expected_raw = 0.25 / std::numbers::pi + 0.5 * std::pow(h.z, 7.0);
  EXPECT_NEAR(raw.eval(wo, wi, kLambda)[0], expected_raw, 1e-6 * expected_raw);
}

TEST(ModifiedBlinnPhong, NormalisationIsTheExactNormalIncidenceAlbedo) {
  // A(n) against a 2D quadrature of ∫ (N . H)^n cos(wo) dwo (the raw lobe lit
  // from the normal; by reciprocity the albedo seen from the normal).
  EXPECT_NEAR(ModifiedBlinnPhong::normal_incidence_albedo(0.0), std::numbers::pi, 1e-12);
  for (double n : {0.5, 1.0, 10.0, 100.0, 1000.0}) {
    const ModifiedBlinnPhong raw(constant_spectrum(0.0), constant_spectrum(1.0), n, false);
    const double quadrature = test::forward_albedo(raw, test::incident(0), kLambda, 0, test::SphereGrid{200, 4, 8});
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

TEST(ModifiedBlinnPhong, ConservesEnergyAndIsExactAtNormalIncidence) {
  std::vector<NamedBsdf> models;
  for (double n : {0.0, 1.0, 10.0, 100.0}) {
    models.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
    models.push_back({"kd 0.5 ks 0.5 n " + std::to_string(n), make(0.5, 0.5, n)});
  }
  test::max_albedo_family(models, test::standard_incidences(), kLambda, 3300, 50000);
  // Normal incidence: the albedo is kd + ks = 1 (the normalisation is exact there).
  std::uint64_t seed = 3400;
  for (const NamedBsdf& m : models) {
    const auto a = test::albedo(*m.bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    EXPECT_NEAR(a.mean, 1.0, 4.0 * a.standard_error + 1e-6) << m.label;
  }
}

TEST(ModifiedBlinnPhong, GlossyAlbedoPeaksAtNormalIncidence) {
  // The claim behind kd + ks <= 1 for every n the glossy albedo is largest at
  // normal incidence (the derivation in the header assumes it).
  std::uint64_t seed = 3500;
  for (double n : {0.5, 2.0, 5.0, 1000.0}) {
    const auto bsdf = make(0.0, 1.0, n);
    const auto a0 = test::albedo(*bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    for (double theta : {10.0, 45.0, 80.0}) {
      const auto a = test::albedo(*bsdf, test::incident(theta), kLambda, 0, seed++, 50000);
      EXPECT_LT(a.mean, a0.mean + 4.0 * (a.standard_error + a0.standard_error)) << "n " << n << " theta " << theta;
    }
  }
}

TEST(ModifiedBlinnPhong, IsReciprocal) {
  for (const NamedBsdf& m : sampling_models())
    EXPECT_LE(test::max_reciprocity_error(*m.bsdf, kLambda, 3600), 1e-5) << m.label;
}

TEST(ModifiedBlinnPhong, FiniteAndNonNegativeAtExtremes) {
  for (double n : {0.0, 1e-6, 1e4})
    for (bool normalized : {true, false}) {
      const auto bsdf = make(0.3, normalized ? 0.7 : 0.1, n, normalized);
      EXPECT_EQ(test::finiteness_failure(*bsdf, kLambda, 3700), "") << "n " << n;
    }
}

TEST(ModifiedBlinnPhong, RejectsInvalidParameters) {
  using test::expect_invalid;
  const Spectrum half = constant_spectrum(0.5);
  expect_invalid([&] { ModifiedBlinnPhong(constant_spectrum(1.2), half, 10); }, {"modified_blinn_phong", "kd"});
  expect_invalid([&] { ModifiedBlinnPhong(half, constant_spectrum(-0.1), 10); }, {"modified_blinn_phong", "ks"});
  expect_invalid([&] { ModifiedBlinnPhong(half, half, -1.0); }, {"modified_blinn_phong", "n"});
  expect_invalid([&] { ModifiedBlinnPhong(half, half, std::nan("")); }, {"modified_blinn_phong", "n"});
  expect_invalid([&] { ModifiedBlinnPhong(half, half, INFINITY); }, {"modified_blinn_phong", "n"});
  expect_invalid([&] { ModifiedBlinnPhong(half, half, 2e6); }, {"modified_blinn_phong", "n"});
  expect_invalid([&] { ModifiedBlinnPhong(constant_spectrum(0.6), constant_spectrum(0.6), 10); },
                 {"modified_blinn_phong: kd + ks = 1.2 at 360 nm exceeds 1 (energy conservation)"});
  // The sum is checked wavelength by wavelength: 1.2 only at 830 nm.
  expect_invalid(
      [&] {
        ModifiedBlinnPhong(tabulated_spectrum({360, 829, 830}, {0.1, 0.1, 0.6}), constant_spectrum(0.6), 10);
      },
      {"modified_blinn_phong: kd + ks", "830 nm", "energy conservation"});
  // Raw parameters do not claim conservation.
  EXPECT_NO_THROW(ModifiedBlinnPhong(constant_spectrum(0.6), constant_spectrum(0.6), 10, false));
  expect_invalid([&] { ModifiedBlinnPhong(half, half, 2e6, false); }, {"modified_blinn_phong", "n"});
}

TEST(ModifiedBlinnPhong, DescribeNamesTheModelAndItsParameterisation) {
  EXPECT_EQ(make(0.3, 0.6, 10)->describe().rfind("modified_blinn_phong (reciprocal, energy conserving;", 0), 0u);
  EXPECT_NE(make(0.3, 0.6, 10, false)->describe().find("raw"), std::string::npos);
}

}  // namespace
}  // namespace candela
