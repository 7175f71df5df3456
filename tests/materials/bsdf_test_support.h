#pragma once
// Statistical checks shared by every BSDF test:
//  * chi_square_test: a goodness-of-fit test of Bsdf::sample against Bsdf::pdf
//    on a binned sphere (as Mitsuba and pbrt do), with bins of equal solid
//    angle in (cos theta, phi), expected counts from Gauss-Legendre quadrature
//    of the pdf over each bin, bins with small expectation pooled, and the
//    p-value from the chi-square distribution;
//  * pdf_integral: the integral of pdf over the sphere (1, or the non-absorbed
//    fraction), by quadrature on the same grid;
//  * albedo: the Monte Carlo estimate of the directional albedo from sample()'s
//    weights, with its standard error.

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "materials/bsdf.h"
#include "support/test_random.h"

namespace candela::test {

struct ChiSquareResult {
  double statistic = 0.0;
  int degrees_of_freedom = 0;
  double p_value = 1.0;
  std::string detail;  // the worst bins, for a failure message
};

// Regularised upper incomplete gamma Q(a, x) (series / continued fraction, Numerical Recipes style).
inline double gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double gln = std::lgamma(a);
  if (x < a + 1.0) {
    double sum = 1.0 / a, del = sum, ap = a;
    for (int n = 0; n < 10000; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return 1.0 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  double b = x + 1.0 - a, c = 1e300, d = 1.0 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

// The random numbers of one sample() call, drawn from rng in the order every
// check draws them: u_lobe, then u.
struct SampleInput {
  float u_lobe = 0.0f;
  glm::vec2 u{0.0f};
};
inline SampleInput next_sample_input(TestRandom& rng) {
  const float u_lobe = static_cast<float>(rng.uniform());
  const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
  return {u_lobe, u};
}

struct SphereGrid {
  int theta_bins = 20;  // in cos theta, over [-1, 1]
  int phi_bins = 40;
  int quadrature = 6;   // Gauss-Legendre points per bin and axis (product rule)
};

inline glm::vec3 direction_from(double z, double phi) {
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return glm::vec3(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)), static_cast<float>(z));
}

// Integrals of pdf over every bin of the grid (row-major, theta then phi).
inline std::vector<double> pdf_bin_integrals(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                                             const SphereGrid& g) {
  // Gauss-Legendre nodes and weights on [-1, 1] by Newton iteration on P_n.
  const int n = g.quadrature;
  std::vector<double> x(n), w(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1, p1 = p2;
      }
      const double dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-15) {
        x[i] = t;
        w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
        break;
      }
    }
  }
  std::vector<double> out(static_cast<std::size_t>(g.theta_bins * g.phi_bins), 0.0);
  const double dz = 2.0 / g.theta_bins, dphi = 2.0 * std::numbers::pi / g.phi_bins;
  for (int i = 0; i < g.theta_bins; ++i)
    for (int j = 0; j < g.phi_bins; ++j) {
      double sum = 0.0;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const double z = -1.0 + dz * (i + 0.5 * (x[a] + 1.0));
          const double phi = dphi * (j + 0.5 * (x[b] + 1.0));
          sum += w[a] * w[b] * bsdf.pdf(wo, direction_from(z, phi), lambda);
        }
      out[static_cast<std::size_t>(i * g.phi_bins + j)] = sum * 0.25 * dz * dphi;
    }
  return out;
}

inline double pdf_integral(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                           const SphereGrid& g = {}) {
  double s = 0.0;
  for (double v : pdf_bin_integrals(bsdf, wo, lambda, g)) s += v;
  return s;
}

inline ChiSquareResult chi_square_test(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                                       std::uint64_t seed, int samples = 200000, const SphereGrid& g = {}) {
  const std::vector<double> expected_p = pdf_bin_integrals(bsdf, wo, lambda, g);
  std::vector<double> observed(expected_p.size(), 0.0);
  TestRandom rng(seed);
  for (int s = 0; s < samples; ++s) {
    SampledWavelengths l = lambda;
    const SampleInput in = next_sample_input(rng);
    const auto bs = bsdf.sample(wo, in.u_lobe, in.u, l);
    if (!bs || bs->delta || !(bs->pdf > 0.0f)) continue;
    const glm::vec3 wi = glm::normalize(bs->wi);
    const double phi = std::atan2(static_cast<double>(wi.y), static_cast<double>(wi.x));
    int i = static_cast<int>((wi.z + 1.0) * 0.5 * g.theta_bins);
    int j = static_cast<int>((phi < 0 ? phi + 2 * std::numbers::pi : phi) / (2 * std::numbers::pi) * g.phi_bins);
    i = std::clamp(i, 0, g.theta_bins - 1);
    j = std::clamp(j, 0, g.phi_bins - 1);
    observed[static_cast<std::size_t>(i * g.phi_bins + j)] += 1.0;
  }
  // Pool bins whose expected count is below 5 into one.
  ChiSquareResult r;
  double pooled_obs = 0.0, pooled_exp = 0.0, total_exp = 0.0, total_obs = 0.0;
  int cells = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < observed.size(); ++k) {
    const double e = expected_p[k] * samples;
    total_exp += e, total_obs += observed[k];
    if (e < 5.0) {
      pooled_obs += observed[k], pooled_exp += e;
      continue;
    }
    const double c = (observed[k] - e) * (observed[k] - e) / e;
    r.statistic += c;
    ++cells;
    if (c > worst) {
      worst = c;
      std::ostringstream d;
      d << "worst bin " << k << ": observed " << observed[k] << ", expected " << e;
      r.detail = d.str();
    }
  }
  // The remainder of the sphere, including the absorbed probability mass
  // (samples that returned nothing are neither observed nor expected).
  if (pooled_exp > 0.0) {
    r.statistic += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / std::max(pooled_exp, 1.0);
    ++cells;
  }
  r.degrees_of_freedom = std::max(1, cells - 1);
  r.p_value = gamma_q(0.5 * r.degrees_of_freedom, 0.5 * r.statistic);
  std::ostringstream d;
  d << r.detail << "; chi2 = " << r.statistic << ", dof = " << r.degrees_of_freedom << ", observed total "
    << total_obs << " vs expected " << total_exp;
  r.detail = d.str();
  return r;
}

// Significance 1e-3 for the whole family of tests, by the Sidak correction.
inline double corrected_significance(int number_of_tests, double alpha = 1e-3) {
  return 1.0 - std::pow(1.0 - alpha, 1.0 / number_of_tests);
}

struct AlbedoEstimate {
  double mean = 0.0, standard_error = 0.0;
};

// The mean of score(result) over `samples` calls of bsdf.sample() (or, with
// importance, sample_importance()) from wo, with random numbers from seed.
template <class Score>
AlbedoEstimate mean_over_samples(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda,
                                 std::uint64_t seed, int samples, bool importance, Score score) {
  TestRandom rng(seed);
  MeanEstimator m;
  for (int s = 0; s < samples; ++s) {
    SampledWavelengths l = lambda;
    const SampleInput in = next_sample_input(rng);
    const std::optional<BsdfSample> bs =
        importance ? bsdf.sample_importance(wo, in.u_lobe, in.u, l) : bsdf.sample(wo, in.u_lobe, in.u, l);
    m.add(score(bs));
  }
  return {m.mean(), m.standard_error()};
}

// Directional albedo at wavelength index k: E[weight] over sample().
inline AlbedoEstimate albedo(const Bsdf& bsdf, const glm::vec3& wo, const SampledWavelengths& lambda, int k,
                             std::uint64_t seed, int samples = 100000) {
  return mean_over_samples(bsdf, wo, lambda, seed, samples, false, [k](const std::optional<BsdfSample>& bs) {
    return bs ? static_cast<double>(bs->weight()[k]) : 0.0;
  });
}

}  // namespace candela::test
