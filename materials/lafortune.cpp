#include "materials/lafortune.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "materials/glossy_lobe.h"
#include "spectral/wavelength_range.h"

namespace candela {
namespace {

constexpr const char* kModel = "lafortune";
constexpr int kTableSize = 513;
constexpr double kPi = std::numbers::pi;

// 16-point Gauss-Legendre rule on [-1, 1] (nodes by Newton iteration on P_16;
// Abramowitz & Stegun 25.4.29), computed once and immutable.
struct GaussLegendre16 {
  std::array<double, 16> x{}, w{};
  GaussLegendre16() {
    constexpr int n = 16;
    for (int i = 0; i < n; ++i) {
      double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        const double dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double dt = p1 / dp;
        t -= dt;
        if (std::abs(dt) < 1e-15 || it == 99) {
          x[static_cast<std::size_t>(i)] = t;
          w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - t * t) * dp * dp);
          break;
        }
      }
    }
  }
};

const GaussLegendre16& gauss_legendre_16() {
  static const GaussLegendre16 rule;
  return rule;
}

// The lobe's magnitude |a|^n and axis cosine t = a_z / |a| for a = C o (component-wise).
struct LobeShape {
  double magnitude = 0.0;  // |a|^n (0 when a = 0)
  double t = 0.0;
  double norm = 0.0;  // |a|
};

LobeShape lobe_shape(double cx, double cy, double cz, double n, double ox, double oy, double oz) {
  const glm::dvec3 a(cx * ox, cy * oy, cz * oz);
  LobeShape s;
  s.norm = glm::length(a);
  if (!(s.norm > 0.0)) return s;
  s.t = std::clamp(a.z / s.norm, -1.0, 1.0);
  s.magnitude = n == 0.0 ? 1.0 : std::exp(n * std::log(s.norm));
  return s;
}

// The table of I_n is uniform in x in [-1, 1] with t = sinh(kappa x) / sinh(kappa):
// for sharp lobes I_n changes over ~1 / sqrt(n + 1) around t = 0 (the axis on
// the horizon), so the nodes are packed there, ~40 per lobe width (linear
// interpolation then errs by < 1e-4); kappa = 0 is the uniform table (n up to ~40).
double table_kappa(double n) {
  const double r = 6.4 / std::sqrt(n + 1.0);  // wanted spacing at 0 (width / 40) over the uniform spacing
  if (r >= 1.0) return 0.0;
  double lo = 0.0, hi = 40.0;  // kappa / sinh(kappa) = r, decreasing in kappa: bisection
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mid / std::sinh(mid) > r ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
double table_t(double x, double kappa) { return kappa == 0.0 ? x : std::sinh(kappa * x) / std::sinh(kappa); }
double table_x(double t, double kappa) { return kappa == 0.0 ? t : std::asinh(t * std::sinh(kappa)) / kappa; }

// Linear interpolation in the table (in x).
double interpolate(const std::vector<double>& table, double kappa, double t) {
  const double x = (table_x(t, kappa) + 1.0) * 0.5 * (kTableSize - 1);
  const int k = std::clamp(static_cast<int>(x), 0, kTableSize - 2);
  const double f = x - k;
  return (1.0 - f) * table[static_cast<std::size_t>(k)] + f * table[static_cast<std::size_t>(k + 1)];
}

}  // namespace

double Lafortune::clipped_lobe_integral(double n, double t) {
  // I_n(t) = ∫_{S^2} max(0, w . axis)^n max(0, w . z) dw with axis . z = t. In
  // coordinates (beta, gamma) around the axis, w . z = t cos(beta) + s sin(beta) cos(gamma)
  // with s = sqrt(1 - t^2), and the gamma integral of max(0, A + B cos gamma),
  // A = t cos(beta), B = s sin(beta) >= 0, is 2 pi max(A, 0) when B <= |A| and
  // 2 (A g + B sin g), g = acos(-A / B), otherwise (the cap of positive cosine).
  t = std::clamp(t, -1.0, 1.0);
  const double s = std::sqrt(std::max(0.0, 1.0 - t * t));
  auto integrand = [&](double beta) {
    const double cb = std::cos(beta), sb = std::sin(beta);
    const double a = t * cb, b = s * sb;
    double g;
    if (b <= std::abs(a)) {
      g = a > 0.0 ? 2.0 * kPi * a : 0.0;
    } else {
      const double g0 = std::acos(std::clamp(-a / b, -1.0, 1.0));
      g = 2.0 * (a * g0 + b * std::sin(g0));
    }
    const double lobe = n == 0.0 ? 1.0 : std::pow(std::max(cb, 0.0), n);
    return lobe * sb * g;
  };
  // Panels: split where the gamma integral changes form (tan beta = |t| / s)
  // and at multiples of the lobe width 1 / sqrt(n + 1), so that sharp lobes
  // are resolved; 16-point Gauss-Legendre on each.
  std::vector<double> breaks{0.0, 0.5 * kPi};
  const double kink = std::atan2(std::abs(t), s);
  if (kink > 0.0 && kink < 0.5 * kPi) breaks.push_back(kink);
  const double width = 1.0 / std::sqrt(n + 1.0);
  for (double k : {0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0})
    if (k * width < 0.5 * kPi) breaks.push_back(k * width);
  // For a non-integer n, cos^n ~ (pi/2 - beta)^n is not smooth at pi/2:
  // panels graded geometrically toward it (the last, of width 2^-40, holds
  // a negligible (2^-40)^(n+1) of the integral).
  if (n != std::floor(n))
    for (int j = 1; j <= 40; ++j) breaks.push_back(0.5 * kPi - std::ldexp(0.5 * kPi, -j));
  std::sort(breaks.begin(), breaks.end());
  const GaussLegendre16& gl = gauss_legendre_16();
  double sum = 0.0;
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double lo = breaks[p], hi = breaks[p + 1];
    if (!(hi > lo)) continue;
    double panel = 0.0;
    for (std::size_t k = 0; k < 16; ++k) panel += gl.w[k] * integrand(0.5 * (lo + hi) + 0.5 * (hi - lo) * gl.x[k]);
    sum += 0.5 * (hi - lo) * panel;
  }
  return sum;
}

Lafortune::Lafortune(Spectrum kd, std::vector<LafortuneLobe> lobes) : kd_(std::move(kd)) {
  check_unit_spectrum(kModel, "kd", kd_);
  if (lobes.size() > kMaxLobes) {
    std::ostringstream m;
    m << kModel << ": " << lobes.size() << " lobes; at most " << kMaxLobes << " are supported";
    throw std::invalid_argument(m.str());
  }
  for (std::size_t li = 0; li < lobes.size(); ++li) {
    const LafortuneLobe& in = lobes[li];
    const std::string name = "lobe " + std::to_string(li);
    check_unit_spectrum(kModel, name + " ks", in.ks);
    check_exponent(kModel, name + " n", in.n);
    if (!std::isfinite(in.cx) || !std::isfinite(in.cy) || !std::isfinite(in.cz)) {
      std::ostringstream m;
      m << kModel << ": " << name << " coefficients (" << in.cx << ", " << in.cy << ", " << in.cz << ") must be finite";
      throw std::invalid_argument(m.str());
    }
    Lobe lobe{in.ks, in.cx, in.cy, in.cz, in.n, std::vector<double>(kTableSize), table_kappa(in.n), 0.0};
    for (int k = 0; k < kTableSize; ++k)
      lobe.table[static_cast<std::size_t>(k)] =
          clipped_lobe_integral(lobe.n, table_t(-1.0 + 2.0 * k / (kTableSize - 1), lobe.kappa));

    // M = max over wo of |a|^n I_n(a_z / |a|). With wo = (sin cos phi, sin sin phi, cos):
    // |a|^2 = sin^2 c2 + cz^2 cos^2, a_z = cz cos, c2 = cx^2 cos^2 phi + cy^2 sin^2 phi
    // ranging over [min, max] of cx^2, cy^2: a search over (theta, c2).
    const double c2_lo = std::min(lobe.cx * lobe.cx, lobe.cy * lobe.cy);
    const double c2_hi = std::max(lobe.cx * lobe.cx, lobe.cy * lobe.cy);
    auto a_at = [&](double theta, double c2, bool exact) {
      theta = std::clamp(theta, 0.0, 0.5 * kPi);
      c2 = std::clamp(c2, c2_lo, c2_hi);
      const double st = std::sin(theta), ct = std::cos(theta);
      const LobeShape sh = lobe_shape(std::sqrt(c2), 0.0, lobe.cz, lobe.n, st, 0.0, ct);
      if (!(sh.magnitude > 0.0)) return 0.0;
      return sh.magnitude * (exact ? clipped_lobe_integral(lobe.n, sh.t) : interpolate(lobe.table, lobe.kappa, sh.t));
    };
    constexpr int kThetaSteps = 180, kC2Steps = 16;
    double best = -1.0, best_theta = 0.0, best_c2 = c2_lo;
    for (int i = 0; i <= kThetaSteps; ++i)
      for (int j = 0; j <= kC2Steps; ++j) {
        const double theta = 0.5 * kPi * i / kThetaSteps, c2 = c2_lo + (c2_hi - c2_lo) * j / kC2Steps;
        const double v = a_at(theta, c2, false);
        if (v > best) best = v, best_theta = theta, best_c2 = c2;
      }
    best = a_at(best_theta, best_c2, true);
    double d_theta = 0.5 * kPi / kThetaSteps, d_c2 = (c2_hi - c2_lo) / kC2Steps;
    for (int round = 0; round < 10; ++round, d_theta *= 0.5, d_c2 *= 0.5) {
      const double t0 = best_theta, c0 = best_c2;
      for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j) {
          if (i == 0 && j == 0) continue;
          const double theta = std::clamp(t0 + i * d_theta, 0.0, 0.5 * kPi);
          const double c2 = std::clamp(c0 + j * d_c2, c2_lo, c2_hi);
          const double v = a_at(theta, c2, true);
          if (v > best) best = v, best_theta = theta, best_c2 = c2;
        }
    }
    if (!std::isfinite(best)) {
      std::ostringstream m;
      m << kModel << ": " << name << " has an unbounded albedo (|C|^n overflows)";
      throw std::invalid_argument(m.str());
    }
    lobe.max_albedo = best;
    lobes_.push_back(std::move(lobe));
  }
  // Energy: kd + sum_i ks_i M_i <= 1 at every wavelength.
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 1.0) {
    double v = kd_(nm);
    for (const Lobe& l : lobes_) v += l.ks(nm) * l.max_albedo;
    if (!(v <= 1.0 + 1e-9)) {
      std::ostringstream m;
      m << kModel << ": kd + sum of lobe albedos = " << v << " at " << nm << " nm exceeds 1 (energy conservation)";
      throw std::invalid_argument(m.str());
    }
  }
}

double Lafortune::albedo(const Lobe& lobe, double ox, double oy, double oz) {
  const LobeShape sh = lobe_shape(lobe.cx, lobe.cy, lobe.cz, lobe.n, ox, oy, oz);
  if (!(sh.magnitude > 0.0)) return 0.0;
  return sh.magnitude * interpolate(lobe.table, lobe.kappa, sh.t);
}

double Lafortune::lobe_albedo(std::size_t i, const glm::vec3& wo) const {
  const glm::dvec3 o = upper_frame(wo, wo.z < 0.0f);
  return albedo(lobes_[i], o.x, o.y, o.z);
}

void Lafortune::probabilities(const glm::dvec3& o, const SampledSpectrum& kd, const SampledSpectrum* ks,
                              double& q_diffuse, double* q_lobes) const {
  // q_d = mean kd over the path's wavelengths, q_i = mean ks_i times A_i(wo).
  q_diffuse = std::max(0.0, static_cast<double>(kd.average()));
  double sum = q_diffuse;
  for (std::size_t i = 0; i < lobes_.size(); ++i) {
    q_lobes[i] = std::max(0.0, ks[i].average() * albedo(lobes_[i], o.x, o.y, o.z));
    sum += q_lobes[i];
  }
  if (sum > 1.0) {
    q_diffuse /= sum;
    for (std::size_t i = 0; i < lobes_.size(); ++i) q_lobes[i] /= sum;
  }
}

SampledSpectrum Lafortune::value(const glm::dvec3& o, const glm::dvec3& i, const SampledSpectrum& kd,
                                 const SampledSpectrum* ks) const {
  SampledSpectrum f = kd * std::numbers::inv_pi_v<float>;
  for (std::size_t k = 0; k < lobes_.size(); ++k) {
    const Lobe& l = lobes_[k];
    // (C_x wo.x wi.x + C_y wo.y wi.y + C_z wo.z wi.z)^n (Lafortune et al. 1997), symmetric term by term.
    const double c = l.cx * (o.x * i.x) + l.cy * (o.y * i.y) + l.cz * (o.z * i.z);
    const double v = cosine_power(c, l.n);
    if (v > 0.0) f += ks[k] * to_finite_float(v);
  }
  return f;
}

float Lafortune::density(const glm::dvec3& o, const glm::dvec3& i, double q_diffuse, const double* q) const {
  double p = q_diffuse * i.z * std::numbers::inv_pi;
  for (std::size_t k = 0; k < lobes_.size(); ++k) {
    if (!(q[k] > 0.0)) continue;
    const Lobe& l = lobes_[k];
    const glm::dvec3 a(l.cx * o.x, l.cy * o.y, l.cz * o.z);
    // (n + 1) / (2 pi) cos^n(wi, a / |a|) (Lafortune & Willems 1994).
    p += q[k] * cosine_power_pdf(glm::dot(a, i) / glm::length(a), l.n);
  }
  return to_finite_float(p);
}

SampledSpectrum Lafortune::eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return SampledSpectrum(0.0f);
  const bool flip = wo.z < 0.0f;  // both sides reflect (bsdf.h); the lobes are invariant
  std::array<SampledSpectrum, kMaxLobes> ks;
  for (std::size_t k = 0; k < lobes_.size(); ++k) ks[k] = lobes_[k].ks.sample(lambda);
  return value(upper_frame(wo, flip), upper_frame(wi, flip), kd_.sample(lambda), ks.data());
}

float Lafortune::pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return 0.0f;
  const bool flip = wo.z < 0.0f;
  const glm::dvec3 o = upper_frame(wo, flip), i = upper_frame(wi, flip);
  std::array<SampledSpectrum, kMaxLobes> ks;
  for (std::size_t k = 0; k < lobes_.size(); ++k) ks[k] = lobes_[k].ks.sample(lambda);
  double q_d;
  std::array<double, kMaxLobes> q{};
  probabilities(o, kd_.sample(lambda), ks.data(), q_d, q.data());
  return density(o, i, q_d, q.data());
}

std::optional<BsdfSample> Lafortune::sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                            SampledWavelengths& lambda) const {
  if (wo.z == 0.0f) return std::nullopt;
  const bool flip = wo.z < 0.0f;
  const glm::dvec3 o = upper_frame(wo, flip);
  const SampledSpectrum kd = kd_.sample(lambda);
  std::array<SampledSpectrum, kMaxLobes> ks;
  for (std::size_t k = 0; k < lobes_.size(); ++k) ks[k] = lobes_[k].ks.sample(lambda);
  double q_d;
  std::array<double, kMaxLobes> q{};
  probabilities(o, kd, ks.data(), q_d, q.data());
  glm::dvec3 i(0.0);
  double acc = q_d;
  if (u_lobe < acc) {
    i = sample_cosine_hemisphere_d(u);
  } else {
    bool chosen = false;
    for (std::size_t k = 0; k < lobes_.size() && !chosen; ++k) {
      acc += q[k];
      if (u_lobe < acc && q[k] > 0.0) {
        const Lobe& l = lobes_[k];
        const glm::dvec3 a(l.cx * o.x, l.cy * o.y, l.cz * o.z);
        i = sample_cosine_power(a / glm::length(a), l.n, u);  // around the lobe's axis
        chosen = true;
      }
    }
    if (!chosen) return std::nullopt;  // absorbed
  }
  if (!(i.z > 0.0)) return std::nullopt;  // below the surface: absorbed
  BsdfSample s;
  s.wi = caller_frame(i, flip);
  // pdf and f of the float direction returned, exactly as pdf() and eval() compute them.
  const glm::dvec3 i_returned = upper_frame(s.wi, flip);
  if (!(i_returned.z > 0.0)) return std::nullopt;
  s.pdf = density(o, i_returned, q_d, q.data());
  if (!(s.pdf > 0.0f)) return std::nullopt;
  s.f = value(o, i_returned, kd, ks.data());  // the full BSDF: weight() is the mixture estimator
  return s;
}

std::string Lafortune::describe() const {
  std::ostringstream d;
  d << "lafortune (reciprocal, energy conserving; kd " << kd_.describe();
  for (const Lobe& l : lobes_)
    d << "; lobe ks " << l.ks.describe() << ", C (" << l.cx << ", " << l.cy << ", " << l.cz << "), n " << l.n;
  d << ")";
  return d.str();
}

}  // namespace candela
