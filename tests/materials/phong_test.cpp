#include "materials/phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/glossy_test_support.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

using test::NamedBsdf;

std::shared_ptr<const Bsdf> make(double kd, double ks, double n, bool normalized = true) {
  return std::make_shared<Phong>(constant_spectrum(kd), constant_spectrum(ks), n, normalized);
}

const SampledWavelengths kLambda = SampledWavelengths::sample_uniform(0.61);

// n in {1, 10, 100} with a diffuse + glossy mix and a pure glossy lobe, a raw
// parameterisation, and kd + ks > 1 (allowed: the lobe probabilities are scaled to sum to 1).
std::vector<NamedBsdf> sampling_models() {
  std::vector<NamedBsdf> m;
  for (double n : {1.0, 10.0, 100.0}) {
    m.push_back({"kd 0.3 ks 0.6 n " + std::to_string(n), make(0.3, 0.6, n)});
    m.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
  }
  m.push_back({"raw kd 0.2 ks 0.05 n 10", make(0.2, 0.05, 10.0, false)});
  m.push_back({"kd 0.6 ks 0.8 n 10", make(0.6, 0.8, 10.0)});
  return m;
}

TEST(Phong, SamplingMatchesPdf) {
  test::chi_square_family(sampling_models(), test::standard_incidences(), kLambda, 1000);
}

TEST(Phong, PdfIntegratesToTheNonAbsorbedFraction) {
  const auto models = sampling_models();
  // Against the fraction of sample() calls that return a direction (100k per case).
  test::pdf_integral_family({models[1], models[5], models[7]}, test::standard_incidences(), kLambda, 1100, 5e-4);
  // Exactly q1 + q2 P, P the part of the cos^n lobe around R(wo) above the surface
  // (independent 1D quadrature; agreement to 2e-5, the quadrature error).
  for (double n : {1.0, 10.0, 100.0})
    for (double theta : {0.0, 30.0, 60.0, 85.0}) {
      const double expected = 0.3 + 0.6 * test::cosine_lobe_above_fraction(theta * std::numbers::pi / 180.0, n);
      EXPECT_NEAR(
          test::pdf_integral(*make(0.3, 0.6, n), test::incident(theta, theta == 60.0), kLambda, test::fine_grid()),
          expected, 2e-5)
          << "n " << n << " theta " << theta;
    }
  // kd + ks = 1.4: q1 = 0.6 / 1.4, q2 = 0.8 / 1.4, nothing absorbed at normal incidence.
  EXPECT_NEAR(test::pdf_integral(*models[7].bsdf, test::incident(0), kLambda, test::fine_grid()), 1.0, 2e-5);
  // Raw: q2 = ks 2 pi / (n + 1).
  EXPECT_NEAR(test::pdf_integral(*models[6].bsdf, test::incident(0), kLambda, test::fine_grid()),
              0.2 + 0.05 * 2.0 * std::numbers::pi / 11.0, 2e-5);
}

TEST(Phong, SampleWeightIsEvalCosOverPdf) {
  test::sample_consistency_family(sampling_models(), test::standard_incidences(), kLambda, 1200);
}

TEST(Phong, EvalIsTheCourseFormula) {
  const Phong bsdf(constant_spectrum(0.25), constant_spectrum(0.5), 7.0);
  const glm::vec3 wo = test::incident(40), wi = test::incident(25, false, 0.4 + std::numbers::pi + 0.2);
  const double r_dot_wo = wi.z * wo.z - wi.x * wo.x - wi.y * wo.y;  // R = 2 (N . wi) N - wi
  const double expected =
      0.25 / std::numbers::pi + 0.5 * 8.0 / (2.0 * std::numbers::pi) * std::pow(r_dot_wo, 7.0) / wi.z;
  EXPECT_NEAR(bsdf.eval(wo, wi, kLambda)[0], expected, 1e-6 * expected);
  const Phong raw(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false);
  const double expected_raw = 0.25 / std::numbers::pi + 0.5 * std::pow(r_dot_wo, 7.0) / wi.z;
  EXPECT_NEAR(raw.eval(wo, wi, kLambda)[0], expected_raw, 1e-6 * expected_raw);
  // Back side: the mirrored pair gives the same value; opposite sides give 0.
  EXPECT_NEAR(bsdf.eval({wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z}, kLambda)[0], expected, 1e-6 * expected);
  EXPECT_TRUE(bsdf.eval(wo, {wi.x, wi.y, -wi.z}, kLambda).is_black());
}

TEST(Phong, PathTracingAlbedoIsAtMostKdPlusKsAndExactAtNormalIncidence) {
  // The albedo the path tracer estimates, ∫ f(wo, wi) cos(wi) dwi, is kd + ks
  // seen from the normal (the normalisation) and less elsewhere.
  std::vector<NamedBsdf> models;
  for (double n : {0.0, 1.0, 10.0, 100.0}) {
    models.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
    models.push_back({"kd 0.5 ks 0.5 n " + std::to_string(n), make(0.5, 0.5, n)});
  }
  test::max_albedo_family(models, test::standard_incidences(), kLambda, 1300, 50000);
  std::uint64_t seed = 1400;
  for (const NamedBsdf& m : models) {
    const auto a = test::albedo(*m.bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    EXPECT_NEAR(a.mean, 1.0, 4.0 * a.standard_error + 1e-6) << m.label;
  }
}

TEST(Phong, IsNotEnergyConserving) {
  // Lit from wi, the reflected fraction ∫ f(wo, wi) cos(wo) dwo grows as
  // 1 / cos(wi): ks (n + 1) / (2 pi) B(1, 3/2) / cos(wi) -> 0.212 / cos(wi)
  // for n = 1 as wi approaches the horizon. Above 1 at 85 degrees.
  const auto bsdf = make(0.0, 1.0, 1.0);
  const double grazing = test::forward_albedo(*bsdf, test::incident(85), kLambda, 0);
  const double normal = test::forward_albedo(*bsdf, test::incident(0), kLambda, 0);
  std::cout << "[ phong    ] reflected fraction of light from 85 deg: " << grazing << ", from the normal: " << normal
            << "\n";
  EXPECT_GT(grazing, 1.5);
  EXPECT_NEAR(normal, 2.0 / 3.0, 1e-4);  // (n + 1) / (n + 2) from the normal
  // Photons scatter with the adjoint (sample_importance): their mean weight is that same fraction.
  const auto photon = test::importance_albedo(*bsdf, test::incident(85), kLambda, 1500);
  EXPECT_NEAR(photon.mean, grazing, 4.0 * photon.standard_error + 1e-3 * grazing);
}

TEST(Phong, IsNotReciprocal) {
  // f(a, b) / f(b, a) = cos(a) / cos(b) for the glossy part (the 1 / (N . Ψ) factor).
  const auto bsdf = make(0.0, 1.0, 10.0);
  const glm::vec3 a = test::incident(10), b = test::incident(70, false, 0.4 + std::numbers::pi);
  const double ratio = bsdf->eval(a, b, kLambda)[0] / bsdf->eval(b, a, kLambda)[0];
  EXPECT_NEAR(ratio, a.z / b.z, 1e-5 * ratio);
  EXPECT_GT(test::max_reciprocity_error(*bsdf, kLambda, 1600), 0.5);
}

TEST(Phong, PhotonsScatterWithTheAdjoint) {
  std::uint64_t seed = 1700;
  for (const NamedBsdf& m : sampling_models())
    for (const glm::vec3& wo : test::standard_incidences()) {
      test::TestRandom rng(seed++);
      for (int s = 0; s < 200; ++s) {
        SampledWavelengths l = kLambda;
        const float u_lobe = static_cast<float>(rng.uniform());
        const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
        const auto bs = m.bsdf->sample_importance(wo, u_lobe, u, l);
        if (!bs) continue;
        EXPECT_EQ(bs->f, m.bsdf->eval(bs->wi, wo, l)) << m.label;
        EXPECT_FLOAT_EQ(bs->pdf, m.bsdf->pdf(wo, bs->wi, l)) << m.label;
      }
    }
}

TEST(Phong, FiniteAndNonNegativeAtExtremes) {
  for (double n : {0.0, 1e-6, 1e4})
    for (bool normalized : {true, false}) {
      const auto bsdf = make(0.3, normalized ? 0.7 : 0.1, n, normalized);
      EXPECT_EQ(test::finiteness_failure(*bsdf, kLambda, 1800), "") << "n " << n;
    }
  // The 1 / (N . Ψ) guard: finite at cos = 1e-7 and at exactly 0 (same side).
  const auto bsdf = make(0.0, 1.0, 1.0);
  const glm::vec3 wo = test::incident(45), wi(0.70710677f, 0.70710677f, 1e-30f);
  EXPECT_TRUE(bsdf->eval(wo, wi, kLambda).is_finite());
}

TEST(Phong, RejectsInvalidParameters) {
  using test::expect_invalid;
  const Spectrum half = constant_spectrum(0.5);
  expect_invalid([&] { Phong(constant_spectrum(1.2), half, 10); }, {"phong", "kd"});
  expect_invalid([&] { Phong(half, constant_spectrum(-0.1), 10); }, {"phong", "ks"});
  expect_invalid(
      [&] {
        Phong(half, tabulated_spectrum({360, 830}, {0.5, -0.2}, Extrapolation::zero, false), 10);
      },
      {"phong: ks is", "nm"});
  expect_invalid([&] { Phong(half, half, -1.0); }, {"phong", "n"});
  expect_invalid([&] { Phong(half, half, std::nan("")); }, {"phong", "n"});
  expect_invalid([&] { Phong(half, half, INFINITY); }, {"phong", "n"});
  // kd + ks > 1 is allowed: the model claims no conservation.
  EXPECT_NO_THROW(Phong(constant_spectrum(0.6), constant_spectrum(0.8), 10));
}

TEST(Phong, DescribeSaysItIsNeitherReciprocalNorConserving) {
  EXPECT_EQ(make(0.3, 0.6, 10)->describe().rfind("phong (original; not reciprocal, not energy conserving;", 0), 0u);
  EXPECT_NE(make(0.3, 0.6, 10, false)->describe().find("raw"), std::string::npos);
}

}  // namespace
}  // namespace candela
