#include "materials/lafortune.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "materials/glossy_test_support.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

using test::NamedBsdf;
constexpr double kPi = std::numbers::pi;

const SampledWavelengths kLambda = SampledWavelengths::sample_uniform(0.29);

LafortuneLobe lobe(double ks, double cx, double cy, double cz, double n) {
  return {constant_spectrum(ks), cx, cy, cz, n};
}

// A Phong lobe C = (-c, -c, c) whose largest albedo, c^n 2 pi / (n + 2) (from
// the normal), is `albedo` (to 1e-9, safely inside the energy check): c is
// chosen so that ks = albedo / (c^n 2 pi / (n + 2)) stays in [0, 1].
LafortuneLobe phong_lobe(double albedo, double n) {
  const double c = n <= 1.0 ? 1.0 : std::pow((n + 2.0) / (2.0 * kPi), 1.0 / n) * (1.0 + 0.05 / n);
  const double m = std::pow(c, n) * 2.0 * kPi / (n + 2.0);
  return lobe(albedo / m * (1.0 - 1e-9), -c, -c, c, n);
}

std::shared_ptr<const Bsdf> make(double kd, std::vector<LafortuneLobe> lobes) {
  return std::make_shared<Lafortune>(constant_spectrum(kd), std::move(lobes));
}

// Phong-like lobes n in {1, 10, 100} (with and without diffuse), a
// retro-reflective lobe, an anisotropic off-specular lobe, two lobes, and a
// spectral lobe weight.
std::vector<NamedBsdf> sampling_models() {
  std::vector<NamedBsdf> m;
  for (double n : {1.0, 10.0, 100.0}) {
    m.push_back({"kd 0.3 phong lobe 0.6 n " + std::to_string(n), make(0.3, {phong_lobe(0.6, n)})});
    m.push_back({"phong lobe 1 n " + std::to_string(n), make(0.0, {phong_lobe(1.0, n)})});
  }
  m.push_back({"kd 0.2 retro C 0.9 n 10", make(0.2, {lobe(1.0, 0.9, 0.9, 0.9, 10.0)})});
  m.push_back({"kd 0.1 off-specular C (-1.05, -0.8, 0.7) n 8", make(0.1, {lobe(0.5, -1.05, -0.8, 0.7, 8.0)})});
  m.push_back({"kd 0.2 phong n 30 + retro n 5", make(0.2, {phong_lobe(0.4, 30.0), lobe(0.3, 0.8, 0.8, 0.8, 5.0)})});
  m.push_back({"spectral lobe weight",
               std::make_shared<Lafortune>(
                   tabulated_spectrum({360, 830}, {0.1, 0.3}),
                   std::vector<LafortuneLobe>{{tabulated_spectrum({360, 830}, {1.0, 0.5}), -1.0, -1.0, 1.0, 20.0}})});
  return m;
}

TEST(Lafortune, ClippedLobeIntegralMatchesClosedForms) {
  for (double n : {0.0, 0.5, 1.0, 10.0, 100.0, 1e4}) {
    EXPECT_NEAR(Lafortune::clipped_lobe_integral(n, 1.0), 2.0 * kPi / (n + 2.0), 1e-9 * 2.0 * kPi / (n + 2.0));
    EXPECT_NEAR(Lafortune::clipped_lobe_integral(n, -1.0), 0.0, 1e-12);
    // Axis on the horizon: B((n + 1) / 2, 3 / 2).
    const double beta = std::exp(std::lgamma((n + 1.0) / 2.0) + std::lgamma(1.5) - std::lgamma(n / 2.0 + 2.0));
    EXPECT_NEAR(Lafortune::clipped_lobe_integral(n, 0.0), beta, 1e-7 * beta) << "n " << n;
  }
  for (double t : {-0.7, -0.2, 0.3, 0.9}) {
    // n = 0: the hemisphere around the axis, clipped cosine: pi (1 + t) / 2.
    EXPECT_NEAR(Lafortune::clipped_lobe_integral(0.0, t), kPi * (1.0 + t) / 2.0, 1e-7);
    // n = 1: two clamped cosines at angle g: (2 / 3) ((pi - g) cos g + sin g).
    const double g = std::acos(t);
    EXPECT_NEAR(Lafortune::clipped_lobe_integral(1.0, t), 2.0 / 3.0 * ((kPi - g) * std::cos(g) + std::sin(g)), 1e-7);
  }
}

TEST(Lafortune, LobeAlbedoBoundsAreExactForPhongAndRetroLobes) {
  for (double n : {0.0, 1.0, 10.0, 100.0}) {
    const Lafortune phong(constant_spectrum(0.0), {lobe(0.0, -0.9, -0.9, 0.9, n)});
    const Lafortune retro(constant_spectrum(0.0), {lobe(0.0, 0.9, 0.9, 0.9, n)});
    const double expected = std::pow(0.9, n) * 2.0 * kPi / (n + 2.0);
    EXPECT_NEAR(phong.max_lobe_albedo(0), expected, 1e-7 * expected) << "n " << n;
    EXPECT_NEAR(retro.max_lobe_albedo(0), expected, 1e-7 * expected) << "n " << n;
  }
  // An off-specular lobe growing toward grazing: the bound is at least the albedo at every incidence.
  const Lafortune off(constant_spectrum(0.0), {lobe(0.0, -1.2, -0.9, 0.6, 5.0)});
  double largest = 0.0;
  for (double theta = 0.0; theta <= 90.0; theta += 0.5)
    for (double phi = 0.0; phi < 6.3; phi += 0.1) {
      const double a = off.lobe_albedo(0, test::incident(theta, false, phi));
      EXPECT_LE(a, off.max_lobe_albedo(0) * (1.0 + 1e-4));  // lobe_albedo's table: relative error < 1e-4
      largest = std::max(largest, a);
    }
  EXPECT_NEAR(largest, off.max_lobe_albedo(0), 1e-3 * largest);
  std::cout << "[ lafort.  ] off-specular lobe: largest albedo " << off.max_lobe_albedo(0) << "\n";
}

TEST(Lafortune, LobeAlbedoTableMatchesTheIntegral) {
  // lobe_albedo (the interpolated table) against |a|^n I_n(a_z / |a|) by direct quadrature.
  double worst = 0.0;
  test::TestRandom rng(4900);
  for (const LafortuneLobe& l :
       {lobe(1.0, -1.0, -1.0, 1.0, 10.0), lobe(1.0, 0.9, 0.9, 0.9, 3.0), lobe(0.7, -1.05, -0.8, 0.7, 8.0),
        lobe(0.5, -0.5, -1.1, 0.2, 0.5), lobe(0.0, -1.0, -1.0, 1.0, 1e4)}) {
    const Lafortune bsdf(constant_spectrum(0.0), {l});
    for (int k = 0; k < 200; ++k) {
      const glm::vec3 wo = test::direction_from(rng.uniform(), 2.0 * kPi * rng.uniform());
      const glm::dvec3 a(l.cx * wo.x, l.cy * wo.y, l.cz * wo.z);
      const double exact = std::pow(glm::length(a), l.n) * Lafortune::clipped_lobe_integral(l.n, a.z / glm::length(a));
      const double rel = std::abs(bsdf.lobe_albedo(0, wo) - exact) / exact;
      EXPECT_LT(rel, 1e-4) << bsdf.describe() << " at wo.z " << wo.z << ": table " << bsdf.lobe_albedo(0, wo)
                           << ", exact " << exact;
      worst = std::max(worst, rel);
    }
  }
  std::cout << "[ lafort.  ] worst relative error of the albedo table " << worst << "\n";
}

TEST(Lafortune, LobeAlbedoIsTheMeanWeight) {
  // A_i(wo) from the load-time table against the Monte Carlo albedo of the lobe alone.
  std::uint64_t seed = 5000;
  for (const LafortuneLobe& l : {lobe(1.0, -1.0, -1.0, 1.0, 10.0), lobe(1.0, 0.9, 0.9, 0.9, 3.0),
                                 lobe(0.7, -1.05, -0.8, 0.7, 8.0), lobe(1.0, -0.5, -1.1, 0.2, 2.0)}) {
    const Lafortune bsdf(constant_spectrum(0.0), {l});
    for (double theta : {0.0, 30.0, 60.0, 85.0}) {
      const glm::vec3 wo = test::incident(theta, theta == 30.0);
      const auto est = test::albedo(bsdf, wo, kLambda, 0, seed++, 50000);
      const double expected = l.ks(500.0) * bsdf.lobe_albedo(0, wo);
      EXPECT_NEAR(est.mean, expected, 4.0 * est.standard_error + 1e-5) << bsdf.describe() << " theta " << theta;
    }
  }
}

TEST(Lafortune, SamplingMatchesPdf) {
  test::chi_square_family(sampling_models(), test::standard_incidences(), kLambda, 5100);
}

TEST(Lafortune, PdfIntegratesToTheNonAbsorbedFraction) {
  const auto models = sampling_models();
  test::pdf_integral_family({models[5], models[7], models[8]}, test::standard_incidences(), kLambda, 5200, 5e-4);
  // A Phong lobe seen from the normal lies above the surface: q_d + q_lobe
  // with q_lobe = ks A(N) = 0.6 exactly (agreement to 2e-5, the quadrature error).
  for (double n : {1.0, 10.0, 100.0})
    EXPECT_NEAR(test::pdf_integral(*make(0.3, {phong_lobe(0.6, n)}), test::incident(0), kLambda, test::fine_grid()),
                0.9, 2e-5)
        << "n " << n;
}

TEST(Lafortune, SampleWeightIsEvalCosOverPdf) {
  test::sample_consistency_family(sampling_models(), test::standard_incidences(), kLambda, 5300);
}

TEST(Lafortune, EvalIsTheFormula) {
  const Lafortune bsdf(constant_spectrum(0.25), {lobe(0.5, -1.05, -0.8, 0.7, 8.0), lobe(0.2, 0.8, 0.8, 0.8, 3.0)});
  const glm::vec3 wo = test::incident(40), wi = test::incident(25, false, 0.4 + kPi + 0.2);
  const double l1 = -1.05 * wo.x * wi.x - 0.8 * wo.y * wi.y + 0.7 * wo.z * wi.z;
  const double l2 = 0.8 * (wo.x * wi.x + wo.y * wi.y + wo.z * wi.z);
  const double expected = 0.25 / kPi + 0.5 * std::pow(l1, 8.0) + 0.2 * std::pow(std::max(l2, 0.0), 3.0);
  EXPECT_NEAR(bsdf.eval(wo, wi, kLambda)[0], expected, 1e-6 * expected);
  EXPECT_NEAR(bsdf.eval({wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z}, kLambda)[0], expected, 1e-6 * expected);
  EXPECT_TRUE(bsdf.eval(wo, {wi.x, wi.y, -wi.z}, kLambda).is_black());
}

TEST(Lafortune, ConservesEnergyAtTheBound) {
  // Materials that meet kd + sum ks_i M_i = 1 exactly.
  std::vector<NamedBsdf> models;
  for (double n : {1.0, 10.0, 100.0}) {
    models.push_back({"phong lobe 1 n " + std::to_string(n), make(0.0, {phong_lobe(1.0, n)})});
    models.push_back({"kd 0.5 phong lobe 0.5 n " + std::to_string(n), make(0.5, {phong_lobe(0.5, n)})});
  }
  const Lafortune probe(constant_spectrum(0.0), {lobe(0.0, -1.05, -0.8, 0.7, 8.0), lobe(0.0, 0.9, 0.9, 0.9, 4.0)});
  const double m0 = probe.max_lobe_albedo(0), m1 = probe.max_lobe_albedo(1);
  models.push_back(
      {"kd 0.2 off-specular + retro at the bound",
       make(0.2, {lobe(0.15 / m0, -1.05, -0.8, 0.7, 8.0), lobe(0.65 / m1 * (1.0 - 1e-9), 0.9, 0.9, 0.9, 4.0)})});
  std::vector<glm::vec3> incidences = test::standard_incidences();
  incidences.push_back(test::incident(89));
  test::max_albedo_family(models, incidences, kLambda, 5400, 50000);
  // The first six peak at normal incidence with albedo exactly 1.
  std::uint64_t seed = 5500;
  for (std::size_t k = 0; k < 6; ++k) {
    const auto a = test::albedo(*models[k].bsdf, test::incident(0), kLambda, 0, seed++, 50000);
    EXPECT_NEAR(a.mean, 1.0, 4.0 * a.standard_error + 1e-5) << models[k].label;
  }
}

TEST(Lafortune, IsReciprocal) {
  for (const NamedBsdf& m : sampling_models())
    EXPECT_LE(test::max_reciprocity_error(*m.bsdf, kLambda, 5600), 1e-5) << m.label;
}

TEST(Lafortune, FiniteAndNonNegativeAtExtremes) {
  for (double n : {0.0, 1e-6, 1e4}) {
    EXPECT_EQ(test::finiteness_failure(*make(0.3, {phong_lobe(0.7, n)}), kLambda, 5700), "") << "n " << n;
    EXPECT_EQ(test::finiteness_failure(*make(0.3, {lobe(0.2, 1.0, 1.0, 1.0, n)}), kLambda, 5800), "") << "n " << n;
  }
  // Degenerate coefficients: no z term (the lobe vanishes at normal incidence), a downward lobe, all zero.
  EXPECT_EQ(test::finiteness_failure(*make(0.3, {lobe(0.5, -1.0, -1.0, 0.0, 5.0)}), kLambda, 5900), "");
  EXPECT_EQ(test::finiteness_failure(*make(0.3, {lobe(0.5, -1.0, -1.0, -1.0, 5.0)}), kLambda, 6000), "");
  EXPECT_EQ(test::finiteness_failure(*make(0.3, {lobe(0.5, 0.0, 0.0, 0.0, 5.0)}), kLambda, 6100), "");
  EXPECT_EQ(test::finiteness_failure(*make(0.3, {lobe(0.5, 0.0, 0.0, 0.0, 0.0)}), kLambda, 6200), "");
}

TEST(Lafortune, RejectsInvalidParameters) {
  using test::expect_invalid;
  expect_invalid([] { Lafortune(constant_spectrum(1.2), {}); }, {"lafortune", "kd"});
  expect_invalid([] { Lafortune(constant_spectrum(0.1), {lobe(-0.1, -1, -1, 1, 2)}); }, {"lafortune", "lobe 0 ks"});
  expect_invalid(
      [] {
        Lafortune(constant_spectrum(0.1), {lobe(0.1, -1, -1, 1, 2), lobe(0.1, -1, -1, 1, -1)});
      },
      {"lafortune", "lobe 1 n"});
  expect_invalid([] { Lafortune(constant_spectrum(0.1), {lobe(0.1, -1, -1, 1, std::nan(""))}); }, {"lafortune", "n"});
  expect_invalid([] { Lafortune(constant_spectrum(0.1), {lobe(0.1, std::nan(""), -1, 1, 2)}); },
                 {"lafortune", "coefficients"});
  expect_invalid([] { Lafortune(constant_spectrum(0.1), {lobe(0.1, -1, -1, INFINITY, 2)}); },
                 {"lafortune", "coefficients"});
  expect_invalid([] { Lafortune(constant_spectrum(0.1), std::vector<LafortuneLobe>(9, lobe(0.0, -1, -1, 1, 2))); },
                 {"lafortune", "lobes"});
  // Energy: kd + ks M = 0.5 + 0.6 > 1 for a Phong lobe.
  expect_invalid([] { Lafortune(constant_spectrum(0.5), {phong_lobe(0.6, 10.0)}); },
                 {"lafortune: kd + sum of lobe albedos = 1.1", "exceeds 1 (energy conservation)"});
  // |C|^n beyond any bound.
  expect_invalid([] { Lafortune(constant_spectrum(0.0), {lobe(0.5, -10, -10, 10, 1e4)}); }, {"lafortune"});
}

TEST(Lafortune, Describe) {
  const std::string d = make(0.3, {lobe(0.5, -1.05, -0.8, 0.7, 8.0)})->describe();
  EXPECT_EQ(d.rfind("lafortune (reciprocal, energy conserving;", 0), 0u);
  EXPECT_NE(d.find("C (-1.05, -0.8, 0.7), n 8"), std::string::npos);
}

}  // namespace
}  // namespace candela
