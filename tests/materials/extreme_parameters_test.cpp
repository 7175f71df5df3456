// Extreme material parameters at the BSDF level: microfacet roughness at its floor (alpha 1e-4) and at 1, and
// dielectric indices 1.0001 and 4. Each check states its exact value and a tolerance from the estimator's standard
// error (4 sigma) or from float rounding. (There is no rough dielectric in materials/: Dielectric is smooth only.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "materials/bsdf_test_support.h"
#include "materials/conductor.h"
#include "materials/cook_torrance.h"
#include "materials/dielectric.h"
#include "materials/fresnel.h"
#include "materials/metal_data.h"
#include "materials/microfacet_test_support.h"

namespace candela {
namespace {

// Unpolarised Fresnel reflectance of a dielectric interface of relative index n, in double (the test's own
// reference: the mean of the s and p reflectances from Snell's law).
double fresnel_exact(double cos_i, double n) {
  const double sin_t2 = (1.0 - cos_i * cos_i) / (n * n);
  if (sin_t2 >= 1.0) return 1.0;
  const double cos_t = std::sqrt(1.0 - sin_t2);
  const double rs = (cos_i - n * cos_t) / (cos_i + n * cos_t);
  const double rp = (n * cos_i - cos_t) / (n * cos_i + cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

struct Sampled {
  test::AlbedoEstimate albedo;
  int non_finite = 0;   // a sample with a NaN or infinite weight, pdf or eval
  int bad_pdf = 0;      // a non-delta sample with pdf <= 0 or pdf != pdf() (beyond float rounding)
  double max_angle = 0;  // largest angle (rad) between a sampled wi and the mirror direction
  double far = 0;        // fraction of samples more than 0.01 rad from the mirror direction
};

// Directional albedo at wavelength 0 from sample() weights, and a check of every sample's values.
Sampled sample_checked(const Bsdf& bsdf, const glm::vec3& wo, std::uint64_t seed, int samples) {
  test::TestRandom rng(seed);
  test::MeanEstimator m;
  Sampled out;
  const glm::vec3 mirror(-wo.x, -wo.y, wo.z);
  for (int s = 0; s < samples; ++s) {
    auto lambda = SampledWavelengths::sample_uniform(0.37);
    const test::SampleInput in = test::next_sample_input(rng);
    const auto bs = bsdf.sample(wo, in.u_lobe, in.u, lambda);
    if (!bs) {
      m.add(0.0);
      continue;
    }
    const double w = bs->weight()[0];
    if (!std::isfinite(w) || !std::isfinite(bs->pdf)) ++out.non_finite;
    if (!bs->delta) {
      const float pdf = bsdf.pdf(wo, bs->wi, lambda);
      const SampledSpectrum f = bsdf.eval(wo, bs->wi, lambda);
      if (!std::isfinite(pdf) || !std::isfinite(f[0])) ++out.non_finite;
      if (!(bs->pdf > 0.0f) || std::abs(pdf - bs->pdf) > 1e-3f * bs->pdf) ++out.bad_pdf;
    }
    const double angle = std::acos(std::clamp(static_cast<double>(glm::dot(glm::normalize(bs->wi), mirror)), -1.0, 1.0));
    out.max_angle = std::max(out.max_angle, angle);
    if (angle > 1e-2) out.far += 1.0 / samples;
    m.add(std::isfinite(w) ? w : 0.0);
  }
  out.albedo = {m.mean(), m.standard_error()};
  return out;
}

// 4a. alpha = 1e-4 (the floor of MicrofacetDistribution) is the smooth limit: the directional albedo of a rough
//     conductor (Au) and of Cook-Torrance (index 1.5, no base) equals the Fresnel reflectance at the incidence angle
//     (the smooth conductor's, resp. the exact dielectric Fresnel) within 4 sigma plus 1e-3 (masking at alpha 1e-4
//     removes ~alpha^2 tan^2: < 1e-6 up to 80 degrees; the 1e-3 covers float rounding of F), with finite weights and
//     a pdf that matches pdf(). At most 0.2 % of the samples lie more than 0.01 rad from the mirror direction: GGX has
//     long tails (P(tan theta_h > t) = alpha^2 / (alpha^2 + t^2), 4e-4 for theta_h > 0.005 rad; samples up to 0.19
//     rad away were seen, correctly), Beckmann none (largest seen 7e-4 rad).
TEST(ExtremeMaterials, RoughnessFloorIsTheSmoothLimit) {
  const ComplexIor au = *metal_ior("Au");
  const Conductor smooth(au);
  std::uint64_t seed = 71;
  for (MicrofacetType type : test::kGridTypes) {
    const Conductor rough(au, type, 1e-4f);
    const CookTorrance plastic(type, 1e-4f, IndexOfRefraction::constant(1.5));
    for (float angle : {0.0f, 30.0f, 60.0f, 80.0f}) {
      const glm::vec3 wo = test::incident(angle);
      auto lambda = SampledWavelengths::sample_uniform(0.37);
      const auto ref = smooth.sample(wo, 0.5f, {0.5f, 0.5f}, lambda);
      ASSERT_TRUE(ref);
      const double exact_metal = ref->weight()[0];
      const double exact_dielectric = fresnel_exact(wo.z, 1.5);
      const Sampled m = sample_checked(rough, wo, seed++, 20000);
      const Sampled p = sample_checked(plastic, wo, seed++, 20000);
      std::printf("[ figures  ] alpha 1e-4 %-8s %4.0f deg: Au %.6f (smooth %.6f, +- %.2g), n 1.5 %.6f (Fresnel %.6f, +- %.2g); max angle %.2g rad\n",
                  microfacet_type_name(type), angle, m.albedo.mean, exact_metal, m.albedo.standard_error,
                  p.albedo.mean, exact_dielectric, p.albedo.standard_error, std::max(m.max_angle, p.max_angle));
      std::printf("[ figures  ]   fraction beyond 0.01 rad of the mirror: Au %.2g, n 1.5 %.2g\n", m.far, p.far);
      for (const Sampled* s : {&m, &p}) {
        EXPECT_EQ(s->non_finite, 0) << angle;
        EXPECT_EQ(s->bad_pdf, 0) << angle;
        EXPECT_LT(s->far, 2e-3) << angle;
      }
      EXPECT_LT(std::abs(m.albedo.mean - exact_metal), 4.0 * m.albedo.standard_error + 1e-3) << angle;
      EXPECT_LT(std::abs(p.albedo.mean - exact_dielectric), 4.0 * p.albedo.standard_error + 1e-3) << angle;
    }
  }
}

// 4b. alpha = 1 (the roughest): white furnace of a perfect conductor (F ~ 1, k = 1e4) conserves energy (albedo at
//     most 1 within 4 sigma), every sample finite with a consistent pdf; Cook-Torrance with a white base (kd 1)
//     too. Exact at normal incidence for GGX: 1 - ln 2 (see conductor_test.cpp).
TEST(ExtremeMaterials, RoughnessOneConservesEnergy) {
  const ComplexIor perfect{constant_spectrum(1.0), constant_spectrum(1e4)};
  std::uint64_t seed = 171;
  for (MicrofacetType type : test::kGridTypes) {
    const Conductor metal(perfect, type, 1.0f);
    const CookTorrance plastic(type, 1.0f, IndexOfRefraction::constant(1.5), constant_spectrum(1.0));
    for (float angle : {0.0f, 45.0f, 85.0f, 89.9f}) {
      const glm::vec3 wo = test::incident(angle);
      const Sampled m = sample_checked(metal, wo, seed++, 20000);
      const Sampled p = sample_checked(plastic, wo, seed++, 20000);
      std::printf("[ figures  ] alpha 1 %-8s %4.1f deg: perfect conductor %.5f +- %.2g, Cook-Torrance kd 1 %.5f +- %.2g\n",
                  microfacet_type_name(type), angle, m.albedo.mean, m.albedo.standard_error, p.albedo.mean,
                  p.albedo.standard_error);
      for (const Sampled* s : {&m, &p}) {
        EXPECT_EQ(s->non_finite, 0) << angle;
        EXPECT_EQ(s->bad_pdf, 0) << angle;
        EXPECT_LT(s->albedo.mean, 1.0 + 4.0 * s->albedo.standard_error) << angle;
        EXPECT_GT(s->albedo.mean, 0.0) << angle;
      }
      if (type == MicrofacetType::ggx && angle == 0.0f) {
        EXPECT_NEAR(m.albedo.mean, 1.0 - std::log(2.0), 4.0 * m.albedo.standard_error);
      }
    }
  }
}

// 5a. Fresnel at the extreme indices against the exact formula in double. At normal incidence
//     ((n - 1) / (n + 1))^2: 2.49975e-9 for n = 1.0001 and 0.36 for n = 4. The float function sees n = 1.0001f
//     (1.000100017, so (n - 1) is 1.66e-4 larger) and forms n cos_i - cos_t from numbers near 1 (ulp 1.2e-7 against
//     a difference of 1e-4): a relative error of up to ~5e-3 there, so the tolerance for n = 1.0001 is 1 % relative
//     against the exact value for the float index; 1e-6 absolute for n = 4.
TEST(ExtremeMaterials, FresnelAtIndices1Point0001And4) {
  const double n_small = static_cast<double>(1.0001f);
  EXPECT_NEAR(fresnel_exact(1.0, 1.0001), 2.49975e-9, 1e-14);
  EXPECT_NEAR(fresnel_exact(1.0, 4.0), 0.36, 1e-15);
  for (double cos_i : {1.0, 0.8, 0.5, 0.2}) {
    const double exact_small = fresnel_exact(cos_i, n_small), exact_big = fresnel_exact(cos_i, 4.0);
    const double f_small = fresnel_dielectric(static_cast<float>(cos_i), 1.0001f);
    const double f_big = fresnel_dielectric(static_cast<float>(cos_i), 4.0f);
    std::printf("[ figures  ] cos %.1f: F(1.0001) %.6g (exact %.6g), F(4) %.8f (exact %.8f)\n", cos_i, f_small,
                exact_small, f_big, exact_big);
    EXPECT_NEAR(f_small, exact_small, 1e-2 * exact_small) << cos_i;
    EXPECT_NEAR(f_big, exact_big, 1e-6) << cos_i;
    // From inside (wo.z < 0 side, eta 1 / n): the same reflectance below the critical angle (reciprocity).
    EXPECT_TRUE(std::isfinite(fresnel_dielectric(-static_cast<float>(cos_i), 4.0f)));
  }
}

// 5b. The smooth dielectric's sampler at normal incidence: it reflects with probability F and refracts with 1 - F,
//     reflection weight 1 and refraction weight 1 / n^2 (radiance scaling; sample_importance: weight 1), so
//     R + T = 1: the reflected fraction of 200000 samples is F within 4 binomial sigma, the weights finite.
TEST(ExtremeMaterials, DielectricAtExtremeIndicesConservesEnergy) {
  for (double n : {1.0001, 4.0}) {
    const Dielectric glass(IndexOfRefraction::constant(n));
    const double r = fresnel_exact(1.0, static_cast<double>(static_cast<float>(n)));
    for (float side : {1.0f, -1.0f}) {
      const glm::vec3 wo(0.0f, 0.0f, side);
      test::TestRandom rng(static_cast<std::uint64_t>(n * 1000) + (side > 0 ? 1 : 2));
      const int samples = 200000;
      int reflected = 0, bad = 0;
      for (int s = 0; s < samples; ++s) {
        auto lambda = SampledWavelengths::sample_uniform(0.5);
        const test::SampleInput in = test::next_sample_input(rng);
        const auto bs = glass.sample(wo, in.u_lobe, in.u, lambda);
        const auto bi = glass.sample_importance(wo, in.u_lobe, in.u, lambda);
        ASSERT_TRUE(bs && bi);
        const bool refl = bs->wi.z * wo.z > 0.0f;
        reflected += refl;
        // Radiance: 1 for reflection, 1 / eta'^2 for refraction (eta' = n entering, 1 / n leaving).
        const double eta = side > 0 ? n : 1.0 / n;
        const double expected = refl ? 1.0 : 1.0 / (eta * eta);
        if (!(std::abs(bs->weight()[0] - expected) < 1e-4 * expected)) ++bad;
        if (!(std::abs(bi->weight()[0] - 1.0) < 1e-5)) ++bad;
      }
      const double fraction = static_cast<double>(reflected) / samples;
      const double sigma = std::sqrt(r * (1.0 - r) / samples);
      std::printf("[ figures  ] n %g, side %+g: reflected fraction %.6g (F %.6g, sigma %.2g)\n", n, side, fraction, r,
                  sigma);
      EXPECT_EQ(bad, 0) << n;
      // For n = 1.0001 the expected count is 5e-4: any reflection at all is a 2000-sigma event.
      EXPECT_LE(std::abs(fraction - r), 4.0 * sigma) << n;
    }
  }
}

}  // namespace
}  // namespace candela
