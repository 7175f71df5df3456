#pragma once
// Checks shared by the glossy-model tests (phong, blinn_phong, modified_phong,
// modified_blinn_phong, ward, lafortune), on top of bsdf_test_support.h:
// a chi-square driver over a family of models and incident directions (one
// Sidak-corrected significance for the whole file), the pdf integral against
// the fraction of sample() calls that return a direction, the consistency of
// sample() with eval() and pdf(), reciprocity, finiteness at extreme angles,
// and the "forward" albedo ∫ f(wo, wi) |cos wo| dwo of non-reciprocal models.
// diffuse_glossy_test_suite.h runs them over every diffuse + glossy model.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/geometric.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "materials/bsdf.h"
#include "materials/bsdf_test_support.h"
#include "support/test_random.h"

namespace candela::test {

// A unit direction at polar angle theta_deg from +z (or from -z when lower),
// azimuth phi (radians; 0.4 is aligned with neither the bins nor the axes).
inline glm::vec3 incident(double theta_deg, bool lower = false, double phi = 0.4) {
  const double t = theta_deg * std::numbers::pi / 180.0;
  const double z = std::cos(t);
  glm::vec3 w = direction_from(z, phi);
  if (lower) w.z = -w.z;
  return w;
}

// The incidences every file tests: theta in {0, 30, 60, 85} on the front side
// and {30, 85} on the back side (wo.z < 0: both sides reflect).
inline std::vector<glm::vec3> standard_incidences() {
  return {incident(0), incident(30), incident(60), incident(85), incident(30, true), incident(85, true)};
}

inline std::string describe_direction(const glm::vec3& w) {
  std::ostringstream d;
  d << "wo (" << w.x << ", " << w.y << ", " << w.z << ")";
  return d.str();
}

struct NamedBsdf {
  std::string label;
  std::shared_ptr<const Bsdf> bsdf;
};

// A grid fine enough for n = 100 and alpha = 0.05 lobes (bins of 0.05 in
// cos theta and 6 degrees in phi, 8 x 8 Gauss points per bin): pdf integrals
// to ~1e-6 (measured against independent 1D quadratures).
inline SphereGrid fine_grid() { return SphereGrid{40, 60, 8}; }
// The same bins with 5 x 5 points for the chi-square expectations: every
// expected count within 0.06 of its Poisson standard deviation (at 1e5
// samples) of the 8 x 8 rule's, for n = 100 and alpha = 0.05 lobes.
inline SphereGrid chi_square_grid() { return SphereGrid{40, 60, 5}; }
// For incidences near the horizon with half-vector lobes (Blinn-Phong, Ward):
// reflecting about a half vector near the normal turns a deviation d of H
// into ~2 cos(theta_o) d of wi in azimuth, so at 85 degrees the lobe is thin
// in azimuth (0.35 degree at Ward alpha 0.05, ~1 degree at Blinn n = 100).
// Bins of 0.5 degree there: pdf integrals to ~5e-6 (6-degree bins: 0.07 off).
inline SphereGrid grazing_grid() { return SphereGrid{40, 720, 4}; }

// Chi-square tests of every model at every incidence, each at the Sidak-corrected
// significance for the whole family; returns the worst p-value.
// grazing_grid, if given, replaces grid where |wo.z| < 0.1 (lobes that are
// thin in azimuth there, e.g. Ward's at alpha 0.05).
inline double chi_square_family(const std::vector<NamedBsdf>& models, const std::vector<glm::vec3>& incidences,
                                const SampledWavelengths& lambda, std::uint64_t seed, int samples = 100000,
                                const SphereGrid& grid = chi_square_grid(),
                                std::optional<SphereGrid> grazing_grid = std::nullopt) {
  const int tests = static_cast<int>(models.size() * incidences.size());
  const double threshold = corrected_significance(tests);
  double worst = 1.0;
  std::string worst_label;
  for (const NamedBsdf& m : models)
    for (const glm::vec3& wo : incidences) {
      const SphereGrid& g = grazing_grid && std::abs(wo.z) < 0.1f ? *grazing_grid : grid;
      const ChiSquareResult r = chi_square_test(*m.bsdf, wo, lambda, seed++, samples, g);
      EXPECT_GT(r.p_value, threshold) << m.label << ", " << describe_direction(wo) << ": " << r.detail;
      if (r.p_value < worst) worst = r.p_value, worst_label = m.label + ", " + describe_direction(wo);
    }
  std::cout << "[ chi2     ] " << tests << " tests, threshold " << threshold << ", worst p = " << worst << " ("
            << worst_label << ")\n";
  return worst;
}

// The fraction of sample() calls that return a direction, with its standard error.
inline AlbedoEstimate returned_fraction(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                                        std::uint64_t seed, int samples = 200000) {
  return mean_over_samples(bsdf, wo, lambda, seed, samples, false,
                           [](const std::optional<BsdfSample>& bs) { return bs.has_value() ? 1.0 : 0.0; });
}

// For sampled directions: pdf equals pdf(), weight() equals eval |cos| / pdf,
// wi is on wo's side, everything finite and non-negative.
struct SampleConsistency {
  int returned = 0;
  double worst_pdf_relative = 0.0;
  double worst_weight_relative = 0.0;
  bool finite_non_negative = true;
  bool same_side = true;
};

inline SampleConsistency sample_consistency(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                                            std::uint64_t seed, int samples = 2000) {
  SampleConsistency c;
  TestRandom rng(seed);
  for (int s = 0; s < samples; ++s) {
    SampledWavelengths l = lambda;
    const SampleInput in = next_sample_input(rng);
    const auto bs = bsdf.sample(wo, in.u_lobe, in.u, l);
    if (!bs) continue;
    ++c.returned;
    if (!same_hemisphere(wo, bs->wi)) c.same_side = false;
    const float p = bsdf.pdf(wo, bs->wi, l);
    c.worst_pdf_relative = std::max(c.worst_pdf_relative, std::abs(double(p) - bs->pdf) / bs->pdf);
    const SampledSpectrum f = bsdf.eval(wo, bs->wi, l);
    const SampledSpectrum w = bs->weight();
    for (int k = 0; k < SampledSpectrum::kSize; ++k) {
      if (!std::isfinite(w[k]) || w[k] < 0.0f || !std::isfinite(bs->f[k]) || bs->f[k] < 0.0f)
        c.finite_non_negative = false;
      const double expected = double(f[k]) * abs_cos_theta(bs->wi) / p;
      const double rel = std::abs(expected - w[k]) / std::max(std::abs(expected), 1e-30);
      if (expected != 0.0 || w[k] != 0.0) c.worst_weight_relative = std::max(c.worst_weight_relative, rel);
    }
    if (!std::isfinite(bs->pdf) || !(bs->pdf > 0.0f)) c.finite_non_negative = false;
  }
  return c;
}

// The largest relative |f(a, b) - f(b, a)| over random pairs on the same side
// (half of them on the back side), at every wavelength.
inline double max_reciprocity_error(const Bsdf& bsdf, const SampledWavelengths& lambda, std::uint64_t seed,
                                    int pairs = 20000) {
  TestRandom rng(seed);
  double worst = 0.0;
  for (int s = 0; s < pairs; ++s) {
    glm::vec3 a = direction_from(rng.uniform(), 2.0 * std::numbers::pi * rng.uniform());
    glm::vec3 b = direction_from(rng.uniform(), 2.0 * std::numbers::pi * rng.uniform());
    if (s % 2) a.z = -a.z, b.z = -b.z;
    const SampledSpectrum fab = bsdf.eval(a, b, lambda), fba = bsdf.eval(b, a, lambda);
    for (int k = 0; k < SampledSpectrum::kSize; ++k) {
      const double m = std::max(std::abs(double(fab[k])), std::abs(double(fba[k])));
      if (m > 0.0) worst = std::max(worst, std::abs(double(fab[k]) - fba[k]) / m);
    }
  }
  return worst;
}

// pdf integrates (by quadrature on grid) to the fraction of sample() calls that
// return a direction: |integral - fraction| <= 4 standard errors + quadrature_tolerance.
// Returns the largest |integral - fraction|.
inline double pdf_integral_family(const std::vector<NamedBsdf>& models, const std::vector<glm::vec3>& incidences,
                                  const SampledWavelengths& lambda, std::uint64_t seed, double quadrature_tolerance,
                                  const SphereGrid& grid = fine_grid(),
                                  std::optional<SphereGrid> grazing_grid = std::nullopt) {
  double worst = 0.0;
  for (const NamedBsdf& m : models)
    for (const glm::vec3& wo : incidences) {
      const double integral =
          pdf_integral(*m.bsdf, wo, lambda, grazing_grid && std::abs(wo.z) < 0.1f ? *grazing_grid : grid);
      const AlbedoEstimate fraction = returned_fraction(*m.bsdf, wo, lambda, seed++, 100000);
      EXPECT_NEAR(integral, fraction.mean, 4.0 * fraction.standard_error + quadrature_tolerance)
          << m.label << ", " << describe_direction(wo);
      EXPECT_LE(integral, 1.0 + quadrature_tolerance) << m.label << ", " << describe_direction(wo);
      worst = std::max(worst, std::abs(integral - fraction.mean));
    }
  std::cout << "[ pdf int  ] worst |integral - returned fraction| = " << worst << "\n";
  return worst;
}

// The probability that a direction drawn from the cos^n lobe (density
// (n + 1) / (2 pi) cos^n alpha) around an axis at polar angle theta_r lands
// above the surface, by a 1D quadrature independent of the harness's: at lobe
// angle alpha the azimuths with z = cos(alpha) cos(theta_r) - sin(alpha) sin(theta_r) cos(phi) > 0
// are a fraction 1 - acos(min(1, cot alpha cot theta_r)) / pi of the circle.
inline double cosine_lobe_above_fraction(double theta_r, double n) {
  const double half_pi = 0.5 * std::numbers::pi;
  auto integrand = [&](double a) {
    const double frac =
        a <= half_pi - theta_r
            ? 1.0
            : 1.0 - std::acos(std::min(1.0, std::cos(a) * std::cos(theta_r) / (std::sin(a) * std::sin(theta_r)))) /
                        std::numbers::pi;
    return (n + 1.0) * std::pow(std::cos(a), n) * std::sin(a) * frac;
  };
  // Composite Simpson on [0, pi/2 - theta_r] and [pi/2 - theta_r, pi/2] (the kink).
  auto simpson = [&](double lo, double hi) {
    const int m = 20000;
    const double h = (hi - lo) / m;
    double sum = integrand(lo) + integrand(hi);
    for (int k = 1; k < m; ++k) sum += (k % 2 ? 4.0 : 2.0) * integrand(lo + k * h);
    return sum * h / 3.0;
  };
  return simpson(0.0, half_pi - theta_r) + (theta_r > 0.0 ? simpson(half_pi - theta_r, half_pi) : 0.0);
}

// sample_consistency at every model and incidence: pdf to 1e-5, weight to 1e-4 relative.
inline void sample_consistency_family(const std::vector<NamedBsdf>& models, const std::vector<glm::vec3>& incidences,
                                      const SampledWavelengths& lambda, std::uint64_t seed) {
  double worst_pdf = 0.0, worst_weight = 0.0;
  for (const NamedBsdf& m : models)
    for (const glm::vec3& wo : incidences) {
      const SampleConsistency c = sample_consistency(*m.bsdf, wo, lambda, seed++);
      const std::string where = m.label + ", " + describe_direction(wo);
      EXPECT_GT(c.returned, 0) << where;
      EXPECT_LT(c.worst_pdf_relative, 1e-5) << where;
      EXPECT_LT(c.worst_weight_relative, 1e-4) << where;
      EXPECT_TRUE(c.finite_non_negative) << where;
      EXPECT_TRUE(c.same_side) << where;
      worst_pdf = std::max(worst_pdf, c.worst_pdf_relative);
      worst_weight = std::max(worst_weight, c.worst_weight_relative);
    }
  std::cout << "[ samples  ] worst relative pdf mismatch " << worst_pdf << ", weight vs eval cos / pdf " << worst_weight
            << "\n";
}

// The directional albedo (test::albedo at wavelength index 0) at every model
// and incidence is <= 1 within 4 standard errors; returns the largest estimate.
inline double max_albedo_family(const std::vector<NamedBsdf>& models, const std::vector<glm::vec3>& incidences,
                                const SampledWavelengths& lambda, std::uint64_t seed, int samples = 100000) {
  double worst = 0.0;
  std::string worst_label;
  for (const NamedBsdf& m : models)
    for (const glm::vec3& wo : incidences) {
      const AlbedoEstimate a = albedo(*m.bsdf, wo, lambda, 0, seed++, samples);
      // 4 standard errors, plus 1e-6 for the float rounding of the weights
      // (a constant weight of exactly 1 has no standard error).
      EXPECT_LE(a.mean, 1.0 + 4.0 * a.standard_error + 1e-6) << m.label << ", " << describe_direction(wo);
      if (a.mean > worst) worst = a.mean, worst_label = m.label + ", " + describe_direction(wo);
    }
  std::cout << "[ albedo   ] largest directional albedo " << worst << " (" << worst_label << ")\n";
  return worst;
}

// Directions that stress the models: grazing (cos = 1e-7) in several azimuths,
// the normal, exact mirror pairs, on both sides.
inline std::vector<glm::vec3> awkward_directions() {
  std::vector<glm::vec3> out;
  const double c = 1e-7, s = std::sqrt(1.0 - c * c);
  for (double phi : {0.0, 0.4, 1.5707963, 3.14159265, 4.0}) {
    const glm::vec3 g(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)),
                      static_cast<float>(c));
    out.push_back(g);
    out.push_back({g.x, g.y, -g.z});
  }
  out.push_back({0.0f, 0.0f, 1.0f});
  out.push_back({0.0f, 0.0f, -1.0f});
  out.push_back(incident(45));
  out.push_back(incident(45, false, 0.4 + std::numbers::pi));  // the mirror direction of incident(45)
  out.push_back(incident(89.9));
  out.push_back(incident(89.9, true));
  return out;
}

// eval, pdf and sample are finite and non-negative for every pair of awkward
// directions (and random u); returns a description of the first failure.
inline std::string finiteness_failure(const Bsdf& bsdf, const SampledWavelengths& lambda, std::uint64_t seed) {
  const std::vector<glm::vec3> dirs = awkward_directions();
  TestRandom rng(seed);
  for (const glm::vec3& wo : dirs) {
    for (const glm::vec3& wi : dirs) {
      const SampledSpectrum f = bsdf.eval(wo, wi, lambda);
      const float p = bsdf.pdf(wo, wi, lambda);
      if (!f.is_finite() || f.min_value() < 0.0f || !std::isfinite(p) || p < 0.0f)
        return "eval/pdf at " + describe_direction(wo) + ", wi " + describe_direction(wi) + ": " + bsdf.describe();
    }
    for (int s = 0; s < 2000; ++s) {
      SampledWavelengths l = lambda;
      const SampleInput in = next_sample_input(rng);
      const auto bs = bsdf.sample(wo, in.u_lobe, in.u, l);
      if (!bs) continue;
      const SampledSpectrum w = bs->weight();
      if (!bs->f.is_finite() || bs->f.min_value() < 0.0f || !std::isfinite(bs->pdf) || !(bs->pdf > 0.0f) ||
          !w.is_finite() || w.min_value() < 0.0f || !std::isfinite(bs->wi.x) || !std::isfinite(bs->wi.y) ||
          !std::isfinite(bs->wi.z))
        return "sample at " + describe_direction(wo) + ": " + bsdf.describe();
    }
  }
  return "";
}

// ∫ f(wo, wi) |cos wo| dwo over wo for a fixed wi, at wavelength index k: the
// fraction of the power arriving from wi that is reflected (energy
// conservation proper), by the harness's quadrature (a Bsdf adaptor whose pdf
// is the integrand).
inline double forward_albedo(const Bsdf& bsdf, const glm::vec3& wi, const SampledWavelengths& lambda, int k,
                             const SphereGrid& grid = fine_grid()) {
  class Integrand final : public Bsdf {
   public:
    Integrand(const Bsdf& b, const glm::vec3& w, int index) : b_(b), wi_(w), k_(index) {}
    SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return {}; }
    float pdf(const glm::vec3&, const glm::vec3& wo, const SampledWavelengths& l) const override {
      return b_.eval(wo, wi_, l)[k_] * abs_cos_theta(wo);
    }
    std::optional<BsdfSample> sample(const glm::vec3&, float, const glm::vec2&, SampledWavelengths&) const override {
      return std::nullopt;
    }
    std::string describe() const override { return "forward albedo integrand"; }

   private:
    const Bsdf& b_;
    glm::vec3 wi_;
    int k_;
  } integrand(bsdf, wi, k);
  return pdf_integral(integrand, wi, lambda, grid);
}

// The mean weight of sample_importance() at wavelength index 0: for a particle
// arriving from wo, the fraction of its power that is reflected.
inline AlbedoEstimate importance_albedo(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                                        std::uint64_t seed, int samples = 100000) {
  return mean_over_samples(bsdf, wo, lambda, seed, samples, true, [](const std::optional<BsdfSample>& bs) {
    return bs ? static_cast<double>(bs->weight()[0]) : 0.0;
  });
}

// Expects construction to throw std::invalid_argument whose message contains every fragment.
inline void expect_invalid(const std::function<void()>& make, const std::vector<std::string>& fragments) {
  try {
    make();
    ADD_FAILURE() << "no exception; expected one mentioning " << fragments.front();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& f : fragments)
      EXPECT_NE(what.find(f), std::string::npos) << "'" << what << "' lacks '" << f << "'";
  }
}

}  // namespace candela::test
