#pragma once
// Shared by the microfacet model tests (Cook-Torrance, rough conductor): the
// parameter grid, sphere grids fine enough for the sharpest lobes, an adapter
// that integrates f |cos| with the harness's quadrature, and a per-sample
// consistency check of sample() against eval() and pdf().

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>

#include "materials/bsdf_test_support.h"
#include "materials/microfacet_distribution.h"

namespace candela::test {

inline constexpr float kGridAlphas[] = {0.05f, 0.3f, 1.0f};
inline constexpr float kGridAnglesDeg[] = {0.0f, 30.0f, 60.0f, 85.0f};
inline constexpr MicrofacetType kGridTypes[] = {MicrofacetType::ggx, MicrofacetType::beckmann};

// wo at polar angle theta (degrees), azimuth 0.7 rad (off the bin edges).
inline glm::vec3 incident(float theta_deg) {
  const float t = theta_deg * std::numbers::pi_v<float> / 180.0f;
  return {std::sin(t) * std::cos(0.7f), std::sin(t) * std::sin(0.7f), std::cos(t)};
}

// Bins no wider than the lobe, so that Gauss-Legendre integrates the pdf in
// each to ~1e-5. At alpha 0.05 the reflected lobe spans ~0.005 in cos(theta)
// around the pole at normal incidence, and ~2 alpha cos(theta_o) rad across
// the plane of incidence elsewhere (0.009 rad at 85 deg: the phi bins).
inline SphereGrid grid_for(float alpha, float angle_deg) {
  if (alpha < 0.1f) {
    if (angle_deg < 15.0f) return {400, 16, 4};
    if (angle_deg < 45.0f) return {100, 96, 4};
    if (angle_deg < 75.0f) return {100, 160, 4};
    return {60, 720, 4};
  }
  if (alpha < 0.5f) return angle_deg < 75.0f ? SphereGrid{50, 64, 4} : SphereGrid{50, 128, 4};
  return {50, 48, 4};
}

// pdf() of this adapter is f(wo, wi) |cos wi| of the wrapped model, so that
// pdf_integral() returns the directional albedo by quadrature.
class EvalCosAsPdf final : public Bsdf {
 public:
  explicit EvalCosAsPdf(const Bsdf& inner, int k) : inner_(inner), k_(k) {}
  SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return {}; }
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& l) const override {
    return inner_.eval(wo, wi, l)[k_] * abs_cos_theta(wi);
  }
  std::optional<BsdfSample> sample(const glm::vec3&, float, const glm::vec2&, SampledWavelengths&) const override {
    return std::nullopt;
  }
  std::string describe() const override { return "f cos of " + inner_.describe(); }

 private:
  const Bsdf& inner_;
  int k_;
};

// Every sample: f == eval(wi), pdf == pdf(wi), weight == eval cos / pdf, all
// finite and non-negative, wi on wo's side. Returns the accepted fraction.
inline double check_samples(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                            std::uint64_t seed, int n) {
  TestRandom rng(seed);
  int accepted = 0;
  for (int i = 0; i < n; ++i) {
    SampledWavelengths l = lambda;
    const float u_lobe = static_cast<float>(rng.uniform());
    const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
    const auto s = bsdf.sample(wo, u_lobe, u, l);
    if (!s) continue;
    ++accepted;
    EXPECT_FALSE(s->delta);
    EXPECT_TRUE(same_hemisphere(wo, s->wi));
    EXPECT_NEAR(glm::length(s->wi), 1.0f, 1e-5f);
    const float p = bsdf.pdf(wo, s->wi, lambda);
    EXPECT_NEAR(s->pdf, p, 1e-4f * p) << bsdf.describe();
    const SampledSpectrum f = bsdf.eval(wo, s->wi, lambda);
    const SampledSpectrum w = s->weight();
    for (int k = 0; k < SampledSpectrum::kSize; ++k) {
      EXPECT_NEAR(s->f[k], f[k], 1e-4f * f[k]);
      const float expected = f[k] * abs_cos_theta(s->wi) / p;
      EXPECT_NEAR(w[k], expected, 1e-4f * expected + 1e-7f);
      EXPECT_TRUE(std::isfinite(w[k]) && w[k] >= 0.0f);
    }
  }
  return static_cast<double>(accepted) / n;
}

}  // namespace candela::test

namespace candela::test {

// The chi-square / pdf-integral grid for one family of models: make(type,
// alpha) builds the model. Every test at the Sidak-corrected significance
// 1e-3 for the whole grid; the pdf integrates to the accepted fraction of
// sample() (1 minus the samples below the horizon). Prints the figures.
template <class Make>
void chi_square_grid(const char* name, Make make, std::uint64_t seed) {
  const auto lambda = SampledWavelengths::sample_uniform(0.37);
  const int tests = static_cast<int>(std::size(kGridTypes) * std::size(kGridAlphas) * std::size(kGridAnglesDeg));
  const double significance = corrected_significance(tests);
  double min_p = 1.0, worst_integral = 0.0;
  for (MicrofacetType type : kGridTypes)
    for (float alpha : kGridAlphas)
      for (float angle : kGridAnglesDeg) {
        const auto bsdf = make(type, alpha);
        const glm::vec3 wo = incident(angle);
        const SphereGrid g = grid_for(alpha, angle);
        const auto r = chi_square_test(bsdf, wo, lambda, seed++, 100000, g);
        EXPECT_GT(r.p_value, significance) << bsdf.describe() << " at " << angle << " deg: " << r.detail;
        min_p = std::min(min_p, r.p_value);
        const double integral = pdf_integral(bsdf, wo, lambda, g);
        const int n = 20000;
        const double accepted = check_samples(bsdf, wo, lambda, seed++, n);
        const double tol = 4.0 * std::sqrt(std::max(accepted * (1.0 - accepted), 1e-4) / n) + 2e-3;
        EXPECT_NEAR(integral, accepted, tol) << bsdf.describe() << " at " << angle << " deg";
        EXPECT_LE(integral, 1.0 + 2e-3) << bsdf.describe() << " at " << angle << " deg";
        worst_integral = std::max(worst_integral, std::abs(integral - accepted));
      }
  std::cout << "[ figures  ] " << name << ": " << tests << " chi-square tests, smallest p " << min_p
            << " (threshold " << significance << "); largest |pdf integral - accepted fraction| " << worst_integral
            << "\n";
}

// Directional albedo over the grid at the hero wavelength: the Monte Carlo
// mean of the weights is <= 1 within 4 sigma and, if quadrature is set, equals
// the quadrature of f |cos| within 4 sigma + 0.3 %. Returns the largest mean.
template <class Make>
double albedo_grid(const char* name, Make make, std::uint64_t seed, bool quadrature, int samples = 20000) {
  const auto lambda = SampledWavelengths::sample_uniform(0.31);
  double largest = 0.0;
  for (MicrofacetType type : kGridTypes)
    for (float alpha : kGridAlphas)
      for (float angle : kGridAnglesDeg) {
        const auto bsdf = make(type, alpha);
        const glm::vec3 wo = incident(angle);
        const AlbedoEstimate a = albedo(bsdf, wo, lambda, 0, seed++, samples);
        EXPECT_LE(a.mean, 1.0 + 4.0 * a.standard_error) << bsdf.describe() << " at " << angle << " deg";
        if (quadrature) {
          const double q = pdf_integral(EvalCosAsPdf(bsdf, 0), wo, lambda, grid_for(alpha, angle));
          EXPECT_NEAR(a.mean, q, 4.0 * a.standard_error + 3e-3 * q) << bsdf.describe() << " at " << angle << " deg";
        }
        largest = std::max(largest, a.mean);
      }
  std::cout << "[ figures  ] " << name << ": largest directional albedo " << largest << "\n";
  return largest;
}

}  // namespace candela::test
