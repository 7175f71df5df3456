#include "materials/microfacet_distribution.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace candela {

namespace {

constexpr double kInvSqrtPi = 0.56418958354775628695;  // 1 / sqrt(pi)

// The inverse error function on (-1, 1), to double precision: Winitzki's
// closed-form approximation (2008, "A handy approximation for the error
// function and its inverse", a = 0.147, about 2e-3 relative) refined by
// Newton steps on erf(y) - x (derivative 2 exp(-y^2) / sqrt(pi)); two steps
// reach about 1e-10, far below float resolution.
double erf_inverse(double x, int newton_steps = 2) {
  x = std::clamp(x, -1.0 + 1e-15, 1.0 - 1e-15);
  constexpr double a = 0.147;
  const double l = std::log1p(-x * x);  // log(1 - x^2) < 0
  const double t = 2.0 / (std::numbers::pi * a) + 0.5 * l;
  double y = std::copysign(std::sqrt(std::sqrt(t * t - l / a) - t), x);
  for (int i = 0; i < newton_steps; ++i) {
    const double step = (std::erf(y) - x) / (2.0 * kInvSqrtPi * std::exp(-y * y));
    if (!std::isfinite(step)) break;
    y -= step;
  }
  return y;
}

// The x slope of a visible normal of the unit-width Beckmann distribution seen
// from polar angle theta in the x-z plane. Slopes (x, y) have density
// exp(-x^2 - y^2) / pi and facet normal (-x, -y, 1) / norm; a facet is seen
// in proportion to its projected area, cos(theta) - x sin(theta), and only
// for x < cot(theta). The x marginal has the cumulative distribution
//   F(x) = [1 + erf(x) + tan(theta) exp(-x^2) / sqrt(pi)] / [the same at x = cot(theta)],
// which is solved for F(x) = u by Newton's method kept inside a shrinking
// bracket (Heitz & d'Eon 2014, "Importance Sampling Microfacet-Based BSDFs
// using the Distribution of Visible Normals", EGSR, section 4, derive this
// sampler; this is our own derivation of the same marginal).
double beckmann_visible_slope_x(double cos_theta, double u) {
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  if (sin_theta < 1e-7) return erf_inverse(2.0 * u - 1.0);  // seen from the normal: every facet alike
  const double tan_theta = sin_theta / cos_theta, cot_theta = cos_theta / sin_theta;
  const auto unnormalised = [&](double x) { return 1.0 + std::erf(x) + tan_theta * kInvSqrtPi * std::exp(-x * x); };
  const double norm = unnormalised(cot_theta);
  const double target = u * norm;
  double lo = -6.0, hi = cot_theta;  // F(-6) < 1e-15
  // Start from (an approximation of) the normal-incidence inverse, kept in the bracket.
  double x = std::clamp(erf_inverse(u * (1.0 + std::erf(cot_theta)) - 1.0, 0), lo, hi);
  for (int i = 0; i < 64; ++i) {
    const double f = unnormalised(x) - target;
    if (std::abs(f) <= 1e-12 * norm) break;
    (f > 0.0 ? hi : lo) = x;
    const double derivative = 2.0 * kInvSqrtPi * std::exp(-x * x) * (1.0 - x * tan_theta);
    double next = derivative > 0.0 ? x - f / derivative : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (hi - lo < 1e-14) break;
    x = next;
  }
  return x;
}

}  // namespace

MicrofacetType microfacet_type_from_name(std::string_view name) {
  if (name == "ggx" || name == "trowbridge-reitz") return MicrofacetType::ggx;
  if (name == "beckmann") return MicrofacetType::beckmann;
  throw std::invalid_argument("microfacet distribution: unknown type \"" + std::string(name) +
                              "\"; expected \"ggx\" or \"beckmann\"");
}

const char* microfacet_type_name(MicrofacetType type) { return type == MicrofacetType::ggx ? "ggx" : "beckmann"; }

MicrofacetDistribution::MicrofacetDistribution(MicrofacetType type, float alpha, std::string_view owner)
    : type_(type), alpha_(alpha) {
  if (std::isnan(alpha) || !(alpha > 0.0f) || alpha > 1.0f) {
    std::ostringstream m;
    m << owner << ": alpha is " << alpha << "; expected a value in (0, 1]";
    throw std::invalid_argument(m.str());
  }
  alpha_ = std::max(alpha, kMinAlpha);
}

float MicrofacetDistribution::alpha_from_roughness(float roughness) {
  if (std::isnan(roughness) || !(roughness > 0.0f) || roughness > 1.0f) {
    std::ostringstream m;
    m << "microfacet distribution: roughness is " << roughness << "; expected a value in (0, 1]";
    throw std::invalid_argument(m.str());
  }
  // alpha = roughness^2 (Burley 2012, "Physically-Based Shading at Disney"; glTF 2.0 specification, appendix B).
  return roughness * roughness;
}

float MicrofacetDistribution::d(const glm::vec3& wm) const {
  const double c = wm.z;
  if (!(c > 0.0)) return 0.0f;
  const double a2 = static_cast<double>(alpha_) * alpha_;
  const double c2 = std::min(1.0, c * c);
  if (type_ == MicrofacetType::ggx) {
    // GGX: D = alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2) (Walter et al. 2007, "Microfacet Models for
    // Refraction through Rough Surfaces", the GGX distribution),
    // written as alpha^2 / (pi (cos^2 (alpha^2 - 1) + 1)^2), which is finite at grazing wm.
    const double t = c2 * (a2 - 1.0) + 1.0;
    return static_cast<float>(a2 / (std::numbers::pi * t * t));
  }
  // Beckmann: D = exp(-tan^2 / alpha^2) / (pi alpha^2 cos^4) (Walter et al. 2007, the Beckmann distribution).
  const double tan2 = (1.0 - c2) / c2;
  const double e = std::exp(-tan2 / a2);
  if (e == 0.0) return 0.0f;
  return static_cast<float>(e / (std::numbers::pi * a2 * c2 * c2));
}

double MicrofacetDistribution::smith_lambda(const glm::vec3& w) const {
  const double c = std::abs(static_cast<double>(w.z));
  if (c >= 1.0) return 0.0;
  const double s2 = std::max(0.0, 1.0 - c * c);
  if (c == 0.0) return std::numeric_limits<double>::infinity();
  const double alpha_tan = alpha_ * std::sqrt(s2) / c;  // alpha tan(theta)
  if (type_ == MicrofacetType::ggx) {
    // GGX: Lambda = (-1 + sqrt(1 + alpha^2 tan^2)) / 2 (Heitz 2014, the Lambda of GGX).
    return 0.5 * (std::sqrt(1.0 + alpha_tan * alpha_tan) - 1.0);
  }
  // Beckmann: with a = 1 / (alpha tan), Lambda = (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi))
  // (Heitz 2014, the Lambda of Beckmann), with erf(a) - 1 = -erfc(a) for accuracy at large a.
  const double a = 1.0 / alpha_tan;
  return 0.5 * (std::exp(-a * a) / (a * std::sqrt(std::numbers::pi)) - std::erfc(a));
}

float MicrofacetDistribution::g1(const glm::vec3& w) const {
  // Smith: G1 = 1 / (1 + Lambda) (Heitz 2014, Smith masking).
  return static_cast<float>(1.0 / (1.0 + smith_lambda(w)));
}

float MicrofacetDistribution::g2(const glm::vec3& wo, const glm::vec3& wi) const {
  // Height-correlated Smith masking-shadowing (Heitz 2014, the height-correlated form).
  return static_cast<float>(1.0 / (1.0 + smith_lambda(wo) + smith_lambda(wi)));
}

float MicrofacetDistribution::visible_d(const glm::vec3& w, const glm::vec3& wm) const {
  // D_w(wm) = G1(w) max(0, w.wm) D(wm) / cos(theta_w) (Heitz 2014, the distribution of visible
  // normals; Heitz 2018).
  const double c = w.z;
  if (!(c > 0.0)) return 0.0f;
  const double dot = glm::dot(w, wm);
  if (!(dot > 0.0)) return 0.0f;
  return static_cast<float>(static_cast<double>(g1(w)) * dot * static_cast<double>(d(wm)) / c);
}

glm::vec3 MicrofacetDistribution::sample_beckmann_visible(const glm::vec3& w, const glm::vec2& u) const {
  // Stretch the view so that the distribution has unit width (Heitz & d'Eon
  // 2014, section 4.1), sample unit-width slopes in the view's azimuthal frame,
  // rotate them to the view's azimuth, unstretch them.
  const double a = alpha_;
  glm::dvec3 ws(a * w.x, a * w.y, static_cast<double>(w.z));
  ws /= std::sqrt(glm::dot(ws, ws));
  const double xs = beckmann_visible_slope_x(ws.z, static_cast<double>(u.x));
  const double ys = erf_inverse(2.0 * static_cast<double>(u.y) - 1.0);
  const double r = std::hypot(ws.x, ws.y);
  const double cos_phi = r > 0.0 ? ws.x / r : 1.0, sin_phi = r > 0.0 ? ws.y / r : 0.0;
  const double sx = a * (cos_phi * xs - sin_phi * ys), sy = a * (sin_phi * xs + cos_phi * ys);
  const glm::dvec3 m = glm::normalize(glm::dvec3(-sx, -sy, 1.0));
  return {static_cast<float>(m.x), static_cast<float>(m.y), static_cast<float>(m.z)};
}

glm::vec3 MicrofacetDistribution::sample_wm(const glm::vec3& w, const glm::vec2& u) const {
  const float a = alpha_;
  const float two_pi = 2.0f * std::numbers::pi_v<float>;
  if (type_ == MicrofacetType::beckmann) return sample_beckmann_visible(w, u);
  // Heitz 2018, the sampling routine of its appendix (isotropic alpha_x = alpha_y = alpha).
  // Stretch the view vector so the distribution becomes the hemisphere's.
  const glm::vec3 vh = glm::normalize(glm::vec3(a * w.x, a * w.y, w.z));
  // Orthonormal basis around it (with the singularity at vh = z handled).
  const float lensq = vh.x * vh.x + vh.y * vh.y;
  const glm::vec3 t1 = lensq > 0.0f ? glm::vec3(-vh.y, vh.x, 0.0f) / std::sqrt(lensq) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 t2 = glm::cross(vh, t1);
  // Parameterisation of the projected area: a disk, the lower half squeezed by (1 + vh.z) / 2.
  const float r = std::sqrt(u.x);
  const float phi = two_pi * u.y;
  const float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  const float s = 0.5f * (1.0f + vh.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  // Reprojection onto the hemisphere, then unstretch.
  const glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
  return glm::normalize(glm::vec3(a * nh.x, a * nh.y, std::max(1e-7f, nh.z)));
}

float MicrofacetDistribution::pdf_wm(const glm::vec3& w, const glm::vec3& wm) const { return visible_d(w, wm); }

std::string MicrofacetDistribution::describe() const {
  std::ostringstream s;
  s << microfacet_type_name(type_) << " alpha " << alpha_;
  return s.str();
}

}  // namespace candela
