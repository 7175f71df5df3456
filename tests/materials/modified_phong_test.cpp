#include "materials/modified_phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/glossy_test_support.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

using test::NamedBsdf;

std::shared_ptr<const Bsdf> make(double kd, double ks, double n, bool normalized = true) {
  return std::make_shared<ModifiedPhong>(constant_spectrum(kd), constant_spectrum(ks), n, normalized);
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
      {"spectral kd/ks n 10", std::make_shared<ModifiedPhong>(tabulated_spectrum({360, 830}, {0.1, 0.5}),
                                                              tabulated_spectrum({360, 830}, {0.8, 0.4}), 10.0)});
  m.push_back({"raw kd 0.2 ks 0.5 n 10", make(0.2, 0.5, 10.0, false)});
  return m;
}

const SampledWavelengths kLambda = SampledWavelengths::sample_uniform(0.37);

TEST(ModifiedPhong, SamplingMatchesPdf) {
  test::chi_square_family(sampling_models(), test::standard_incidences(), kLambda, 100);
}

TEST(ModifiedPhong, PdfIntegratesToTheNonAbsorbedFraction) {
  const auto models = sampling_models();
  // Against the fraction of sample() calls that return a direction (100k
  // samples per case; the quadrature error of fine_grid() is below 5e-4).
  test::pdf_integral_family({models[0], models[5], models[7]}, test::standard_incidences(), kLambda, 200, 5e-4);
  // Exactly: q1 + q2 P, with P the part of the glossy lobe around the mirror
  // direction that lies above the surface (1 at normal incidence), by an
  // independent 1D quadrature (agreement to 2e-5: the quadrature error).
  double worst = 0.0;
  for (double n : {1.0, 10.0, 100.0})
    for (double theta : {0.0, 30.0, 60.0, 85.0})
      for (bool lower : {false, true}) {
        const double expected = 0.3 + 0.6 * test::cosine_lobe_above_fraction(theta * std::numbers::pi / 180.0, n);
        const double integral =
            test::pdf_integral(*make(0.3, 0.6, n), test::incident(theta, lower), kLambda, test::fine_grid());
        EXPECT_NEAR(integral, expected, 2e-5) << "n " << n << " theta " << theta << (lower ? " back side" : "");
        worst = std::max(worst, std::abs(integral - expected));
      }
  std::cout << "[ pdf int  ] worst |integral - (q1 + q2 P)| = " << worst << "\n";
  // Spectral kd, ks: q1 + q2 is the mean of kd + ks over the path's four wavelengths.
  double q = 0.0;
  for (int k = 0; k < SampledSpectrum::kSize; ++k) {
    const double x = (kLambda[k] - 360.0) / 470.0;
    q += ((0.1 + 0.4 * x) + (0.8 - 0.4 * x)) / SampledSpectrum::kSize;
  }
  EXPECT_NEAR(test::pdf_integral(*models[6].bsdf, test::incident(0), kLambda, test::fine_grid()), q, 5e-4);
  // Raw: q2 = 2 pi ks / (n + 2) (the course's q2).
  EXPECT_NEAR(test::pdf_integral(*models[7].bsdf, test::incident(0), kLambda, test::fine_grid()),
              0.2 + 2.0 * std::numbers::pi * 0.5 / 12.0, 5e-4);
}

TEST(ModifiedPhong, SampleWeightIsEvalCosOverPdf) {
  test::sample_consistency_family(sampling_models(), test::standard_incidences(), kLambda, 300);
}

TEST(ModifiedPhong, EvalIsTheNormalizedFormula) {
  const ModifiedPhong bsdf(constant_spectrum(0.25), constant_spectrum(0.5), 7.0);
  const glm::vec3 wo = test::incident(40), wi = test::incident(25, false, 0.4 + std::numbers::pi + 0.2);
  const double c = wo.z * wi.z - wo.x * wi.x - wo.y * wi.y;  // cos(wi, mirror of wo)
  const double expected = 0.25 / std::numbers::pi + 0.5 * 9.0 / (2.0 * std::numbers::pi) * std::pow(c, 7.0);
  EXPECT_NEAR(bsdf.eval(wo, wi, kLambda)[0], expected, 1e-6 * expected);
  // Back side: the mirrored pair gives the same value; opposite sides give 0.
  const glm::vec3 wo_b{wo.x, wo.y, -wo.z}, wi_b{wi.x, wi.y, -wi.z};
  EXPECT_NEAR(bsdf.eval(wo_b, wi_b, kLambda)[0], expected, 1e-6 * expected);
  EXPECT_TRUE(bsdf.eval(wo, wi_b, kLambda).is_black());
  EXPECT_EQ(bsdf.pdf(wo, wi_b, kLambda), 0.0f);
  // Raw: the course's k_s itself.
  const ModifiedPhong raw(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false);
  const double expected_raw = 0.25 / std::numbers::pi + 0.5 * std::pow(c, 7.0);
  EXPECT_NEAR(raw.eval(wo, wi, kLambda)[0], expected_raw, 1e-6 * expected_raw);
}

TEST(ModifiedPhong, ConservesEnergyAndIsExactAtNormalIncidence) {
  std::vector<NamedBsdf> models;
  for (double n : {0.0, 1.0, 10.0, 100.0}) {
    models.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
    models.push_back({"kd 0.5 ks 0.5 n " + std::to_string(n), make(0.5, 0.5, n)});
  }
  test::max_albedo_family(models, test::standard_incidences(), kLambda, 400, 50000);
  // Normal incidence: the albedo is kd + ks = 1 (the normalisation is exact there).
  std::uint64_t seed = 500;
  for (const NamedBsdf& m : models) {
    const auto a = test::albedo(*m.bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    EXPECT_NEAR(a.mean, 1.0, 4.0 * a.standard_error + 1e-6) << m.label;
  }
}

TEST(ModifiedPhong, GlossyAlbedoPeaksAtNormalIncidence) {
  // The claim behind kd + ks <= 1 (Lafortune & Willems 1994): for every n the
  // glossy albedo is largest at normal incidence.
  std::uint64_t seed = 600;
  for (double n : {0.5, 2.0, 5.0, 1000.0}) {
    const auto bsdf = make(0.0, 1.0, n);
    const auto a0 = test::albedo(*bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    for (double theta : {10.0, 45.0, 80.0}) {
      const auto a = test::albedo(*bsdf, test::incident(theta), kLambda, 0, seed++, 50000);
      EXPECT_LT(a.mean, a0.mean + 4.0 * (a.standard_error + a0.standard_error)) << "n " << n << " theta " << theta;
    }
  }
}

TEST(ModifiedPhong, IsReciprocal) {
  for (const NamedBsdf& m : sampling_models())
    EXPECT_LE(test::max_reciprocity_error(*m.bsdf, kLambda, 700), 1e-5) << m.label;
}

TEST(ModifiedPhong, FiniteAndNonNegativeAtExtremes) {
  for (double n : {0.0, 1e-6, 1e4})
    for (bool normalized : {true, false}) {
      const auto bsdf = make(0.3, normalized ? 0.7 : 0.1, n, normalized);
      EXPECT_EQ(test::finiteness_failure(*bsdf, kLambda, 800), "") << "n " << n;
    }
}

TEST(ModifiedPhong, RejectsInvalidParameters) {
  using test::expect_invalid;
  const Spectrum half = constant_spectrum(0.5);
  expect_invalid([&] { ModifiedPhong(constant_spectrum(1.2), half, 10); }, {"modified_phong", "kd"});
  expect_invalid([&] { ModifiedPhong(half, constant_spectrum(-0.1), 10); }, {"modified_phong", "ks"});
  expect_invalid([&] { ModifiedPhong(half, half, -1.0); }, {"modified_phong", "n"});
  expect_invalid([&] { ModifiedPhong(half, half, std::nan("")); }, {"modified_phong", "n"});
  expect_invalid([&] { ModifiedPhong(half, half, INFINITY); }, {"modified_phong", "n"});
  expect_invalid([&] { ModifiedPhong(half, half, 2e6); }, {"modified_phong", "n"});
  expect_invalid([&] { ModifiedPhong(constant_spectrum(0.6), constant_spectrum(0.6), 10); },
                 {"modified_phong: kd + ks = 1.2 at 360 nm exceeds 1 (energy conservation)"});
  // The sum is checked wavelength by wavelength: 1.2 only at 830 nm.
  expect_invalid(
      [&] {
        ModifiedPhong(tabulated_spectrum({360, 829, 830}, {0.1, 0.1, 0.6}), constant_spectrum(0.6), 10);
      },
      {"modified_phong: kd + ks", "830 nm", "energy conservation"});
  // Raw parameters do not claim conservation.
  EXPECT_NO_THROW(ModifiedPhong(constant_spectrum(0.6), constant_spectrum(0.6), 10, false));
}

TEST(ModifiedPhong, DescribeNamesTheModelAndItsParameterisation) {
  EXPECT_EQ(make(0.3, 0.6, 10)->describe().rfind("modified_phong (reciprocal, energy conserving;", 0), 0u);
  EXPECT_NE(make(0.3, 0.6, 10, false)->describe().find("raw"), std::string::npos);
}

}  // namespace
}  // namespace candela
