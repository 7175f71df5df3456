#include "materials/glossy_lobe.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "geometry/frame.h"
#include "geometry/shape_sampling.h"
#include "spectral/wavelength_range.h"

namespace candela {

glm::vec3 caller_frame(const glm::dvec3& w, bool flip) {
  return {static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(flip ? -w.z : w.z)};
}

double cosine_power(double c, double n) {
  if (!(c > 0.0)) return 0.0;
  return n == 0.0 ? 1.0 : std::pow(c, n);
}

glm::dvec3 sample_cosine_power(const glm::dvec3& axis, double n, const glm::vec2& u) {
  // Inverting the cumulative distribution of cos^n (Lafortune & Willems 1994):
  // P(cos > c) = 1 - c^(n + 1), so cos = (1 - u0)^(1 / (n + 1)).
  // 1 - u0 lies in (0, 1], so the logarithm is finite.
  const double log_c = std::log1p(-static_cast<double>(u.x)) / (n + 1.0);
  const double cos_a = std::exp(log_c);
  const double sin_a = std::sqrt(std::max(0.0, -std::expm1(2.0 * log_c)));  // 1 - cos^2 without cancellation
  const double phi = 2.0 * std::numbers::pi * static_cast<double>(u.y);
  glm::dvec3 b1, b2;
  orthonormal_basis(axis, b1, b2);  // Duff et al. 2017 (geometry/frame.h)
  return sin_a * std::cos(phi) * b1 + sin_a * std::sin(phi) * b2 + cos_a * axis;
}

double cosine_power_pdf(double c, double n) {
  // Normalisation over the hemisphere around the axis:
  // int_0^{2 pi} int_0^{pi/2} cos^n sin d(theta) d(phi) = 2 pi / (n + 1).
  return (n + 1.0) * 0.5 * std::numbers::inv_pi * cosine_power(c, n);
}

glm::dvec3 sample_cosine_hemisphere_d(const glm::vec2& u) {
  // Malley's method on Shirley & Chiu's concentric disk (as hemisphere_sampling.h).
  const glm::vec2 d = sample_concentric_disk(u);
  const double x = d.x, y = d.y;
  return {x, y, std::sqrt(std::max(0.0, 1.0 - x * x - y * y))};
}

float to_finite_float(double x) {
  if (!(x > 0.0)) return 0.0f;
  constexpr double kMax = std::numeric_limits<float>::max();
  return x < kMax ? static_cast<float>(x) : std::numeric_limits<float>::max();
}

LobeProbabilities lobe_probabilities(double diffuse_energy, double glossy_energy) {
  LobeProbabilities q{std::max(0.0, diffuse_energy), std::max(0.0, glossy_energy)};
  const double sum = q.diffuse + q.glossy;
  if (sum > 1.0) q.diffuse /= sum, q.glossy /= sum;
  return q;
}

void check_unit_spectrum(const std::string& model, const std::string& name, const Spectrum& s) {
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 1.0) {
    const double v = s(nm);
    if (!std::isfinite(v) || v < 0.0 || v > 1.0 + 1e-9) {
      std::ostringstream m;
      m << model << ": " << name << " is " << v << " at " << nm << " nm; expected a value in [0, 1]";
      throw std::invalid_argument(m.str());
    }
  }
}

void check_exponent(const std::string& model, const std::string& name, double n) {
  if (!std::isfinite(n) || n < 0.0 || n > kMaxExponent) {
    std::ostringstream m;
    m << model << ": exponent " << name << " = " << n << " must be finite and in [0, " << kMaxExponent << "]";
    throw std::invalid_argument(m.str());
  }
}

void check_energy(const std::string& model, const std::string& label, const Spectrum& kd, const Spectrum& ks,
                  double scale) {
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 1.0) {
    const double v = kd(nm) + scale * ks(nm);
    if (!(v <= 1.0 + 1e-9)) {
      std::ostringstream m;
      m << model << ": " << label << " = " << v << " at " << nm << " nm exceeds 1 (energy conservation)";
      throw std::invalid_argument(m.str());
    }
  }
}

void check_cosine_power_parameters(const std::string& model, const Spectrum& kd, const Spectrum& ks, double n) {
  check_unit_spectrum(model, "kd", kd);
  check_unit_spectrum(model, "ks", ks);
  check_exponent(model, "n", n);
}

std::string describe_cosine_power_model(const std::string& model, const std::string& claims, const Spectrum& kd,
                                        const Spectrum& ks, const CosinePowerLobe& lobe) {
  std::ostringstream d;
  d << model << " (" << claims << "; kd " << kd.describe() << ", ks " << ks.describe() << ", n " << lobe.n << ", "
    << (lobe.normalized ? "normalized" : "raw") << ")";
  return d.str();
}

}  // namespace candela
