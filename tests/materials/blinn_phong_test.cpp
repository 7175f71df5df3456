#include "materials/blinn_phong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/glossy_test_support.h"
#include "materials/modified_blinn_phong.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

using test::NamedBsdf;

std::shared_ptr<const Bsdf> make(double kd, double ks, double n, bool normalized = true) {
  return std::make_shared<BlinnPhong>(constant_spectrum(kd), constant_spectrum(ks), n, normalized);
}

// ∫_{H+} (N . H)^n dwi seen from the normal: 8 pi (1 - 2^{-(n+2)/2}) / (n + 2).
double normal_albedo_per_course_ks(double n) {
  return 8.0 * std::numbers::pi * (1.0 - std::pow(2.0, -(n + 2.0) / 2.0)) / (n + 2.0);
}

const SampledWavelengths kLambda = SampledWavelengths::sample_uniform(0.83);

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

TEST(BlinnPhong, SamplingMatchesPdf) {
  // test::grazing_grid() at 85 degrees, where the reflected lobe is thin in azimuth.
  test::chi_square_family(sampling_models(), test::standard_incidences(), kLambda, 2000, 100000,
                          test::chi_square_grid(), test::grazing_grid());
}

TEST(BlinnPhong, PdfIntegratesToTheNonAbsorbedFraction) {
  const auto models = sampling_models();
  // Against the fraction of sample() calls that return a direction (100k per case).
  test::pdf_integral_family({models[1], models[5], models[7]}, test::standard_incidences(), kLambda, 2100, 5e-4,
                            test::fine_grid(), test::grazing_grid());
  // From the normal, H beyond 45 degrees reflects below the surface:
  // q1 + q2 (1 - 2^{-(n+1)/2}) exactly (agreement to 2e-5, the quadrature error).
  for (double n : {1.0, 10.0, 100.0})
    for (bool lower : {false, true})
      EXPECT_NEAR(test::pdf_integral(*make(0.3, 0.6, n), test::incident(0, lower), kLambda, test::fine_grid()),
                  0.3 + 0.6 * (1.0 - std::pow(2.0, -(n + 1.0) / 2.0)), 2e-5)
          << "n " << n;
  // Raw: q2 = ks 8 pi (1 - 2^{-(n+2)/2}) / (n + 2).
  EXPECT_NEAR(test::pdf_integral(*models[6].bsdf, test::incident(0), kLambda, test::fine_grid()),
              0.2 + 0.05 * normal_albedo_per_course_ks(10.0) * (1.0 - std::pow(2.0, -5.5)), 2e-5);
}

TEST(BlinnPhong, SampleWeightIsEvalCosOverPdf) {
  test::sample_consistency_family(sampling_models(), test::standard_incidences(), kLambda, 2200);
}

TEST(BlinnPhong, EvalIsTheCourseFormula) {
  const BlinnPhong bsdf(constant_spectrum(0.25), constant_spectrum(0.5), 7.0);
  const glm::vec3 wo = test::incident(40), wi = test::incident(25, false, 0.4 + std::numbers::pi + 0.2);
  const glm::vec3 h = glm::normalize(wo + wi);
  const double expected = 0.25 / std::numbers::pi + 0.5 / normal_albedo_per_course_ks(7.0) * std::pow(h.z, 7.0) / wi.z;
  EXPECT_NEAR(bsdf.eval(wo, wi, kLambda)[0], expected, 1e-6 * expected);
  const BlinnPhong raw(constant_spectrum(0.25), constant_spectrum(0.5), 7.0, false);
  const double expected_raw = 0.25 / std::numbers::pi + 0.5 * std::pow(h.z, 7.0) / wi.z;
  EXPECT_NEAR(raw.eval(wo, wi, kLambda)[0], expected_raw, 1e-6 * expected_raw);
  EXPECT_NEAR(bsdf.eval({wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z}, kLambda)[0], expected, 1e-6 * expected);
  EXPECT_TRUE(bsdf.eval(wo, {wi.x, wi.y, -wi.z}, kLambda).is_black());
}

TEST(BlinnPhong, PathTracingAlbedoIsAtMostKdPlusKsAndExactAtNormalIncidence) {
  std::vector<NamedBsdf> models;
  for (double n : {0.0, 1.0, 10.0, 100.0}) {
    models.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
    models.push_back({"kd 0.5 ks 0.5 n " + std::to_string(n), make(0.5, 0.5, n)});
  }
  test::max_albedo_family(models, test::standard_incidences(), kLambda, 2300, 50000);
  std::uint64_t seed = 2400;
  for (const NamedBsdf& m : models) {
    const auto a = test::albedo(*m.bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    EXPECT_NEAR(a.mean, 1.0, 4.0 * a.standard_error + 1e-6) << m.label;
  }
  // The normalisation's premise: seen from the normal the glossy albedo is largest.
  for (double n : {0.5, 2.0, 5.0, 1000.0}) {
    const auto bsdf = make(0.0, 1.0, n);
    const auto a0 = test::albedo(*bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    for (double theta : {10.0, 45.0, 80.0}) {
      const auto a = test::albedo(*bsdf, test::incident(theta), kLambda, 0, seed++, 50000);
      EXPECT_LT(a.mean, a0.mean + 4.0 * (a.standard_error + a0.standard_error)) << "n " << n << " theta " << theta;
    }
  }
}

TEST(BlinnPhong, IsNotEnergyConserving) {
  const auto bsdf = make(0.0, 1.0, 1.0);
  const double grazing = test::forward_albedo(*bsdf, test::incident(85), kLambda, 0);
  const double normal = test::forward_albedo(*bsdf, test::incident(0), kLambda, 0);
  std::cout << "[ blinn    ] reflected fraction of light from 85 deg: " << grazing << ", from the normal: " << normal
            << "\n";
  EXPECT_GT(grazing, 1.5);
  // From the normal: ks A(1) / (8 pi (1 - 2^{-3/2}) / 3), A the modified model's normal albedo.
  EXPECT_NEAR(normal, ModifiedBlinnPhong::normal_incidence_albedo(1.0) / normal_albedo_per_course_ks(1.0), 1e-4);
  const auto photon = test::importance_albedo(*bsdf, test::incident(85), kLambda, 2500);
  EXPECT_NEAR(photon.mean, grazing, 4.0 * photon.standard_error + 1e-3 * grazing);
}

TEST(BlinnPhong, IsNotReciprocal) {
  const auto bsdf = make(0.0, 1.0, 10.0);
  const glm::vec3 a = test::incident(10), b = test::incident(70, false, 0.4 + std::numbers::pi);
  const double ratio = bsdf->eval(a, b, kLambda)[0] / bsdf->eval(b, a, kLambda)[0];
  EXPECT_NEAR(ratio, a.z / b.z, 1e-5 * ratio);
  EXPECT_GT(test::max_reciprocity_error(*bsdf, kLambda, 2600), 0.5);
}

TEST(BlinnPhong, PhotonsScatterWithTheAdjoint) {
  std::uint64_t seed = 2700;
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

TEST(BlinnPhong, FiniteAndNonNegativeAtExtremes) {
  for (double n : {0.0, 1e-6, 1e4})
    for (bool normalized : {true, false}) {
      const auto bsdf = make(0.3, normalized ? 0.7 : 0.1, n, normalized);
      EXPECT_EQ(test::finiteness_failure(*bsdf, kLambda, 2800), "") << "n " << n;
    }
}

TEST(BlinnPhong, RejectsInvalidParameters) {
  using test::expect_invalid;
  const Spectrum half = constant_spectrum(0.5);
  expect_invalid([&] { BlinnPhong(constant_spectrum(1.2), half, 10); }, {"blinn_phong", "kd"});
  expect_invalid([&] { BlinnPhong(half, constant_spectrum(-0.1), 10); }, {"blinn_phong", "ks"});
  expect_invalid([&] { BlinnPhong(half, half, -1.0); }, {"blinn_phong", "n"});
  expect_invalid([&] { BlinnPhong(half, half, std::nan("")); }, {"blinn_phong", "n"});
  expect_invalid([&] { BlinnPhong(half, half, INFINITY); }, {"blinn_phong", "n"});
  EXPECT_NO_THROW(BlinnPhong(constant_spectrum(0.6), constant_spectrum(0.8), 10));
}

TEST(BlinnPhong, DescribeSaysItIsNeitherReciprocalNorConserving) {
  EXPECT_EQ(make(0.3, 0.6, 10)->describe().rfind("blinn_phong (original; not reciprocal, not energy conserving;", 0),
            0u);
  EXPECT_NE(make(0.3, 0.6, 10, false)->describe().find("raw"), std::string::npos);
}

}  // namespace
}  // namespace candela
