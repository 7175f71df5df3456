#include "spectral/rgb_to_spectrum.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/colorimetry.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Normalised wavelength, with the wavelength first clamped to the CIE range.
double normalised_wavelength(double nm) {
  return (std::clamp(nm, kCieMinNm, kCieMaxNm) - kSigmoidCentreNm) / kSigmoidHalfWidthNm;
}

// S(x) = 1/2 + x / (2q), q = sqrt(1 + x^2), written without cancellation:
// (q + x) / (2q) = 1 / (2q (q - x)) for x < 0, and symmetrically for x >= 0.
// Exactly 0 and 1 at -inf and +inf (q overflows to inf for |x| > ~1e154,
// which gives the right limits too), and never outside [0, 1].
double sigmoid(double x) {
  const double q = std::sqrt(1.0 + x * x);
  if (x < 0.0) return 0.5 / (q * (q - x));
  return 1.0 - 0.5 / (q * (q + x));
}

// The inverse of S on [0, 1]: x = (2v - 1) / (2 sqrt(v (1 - v))), +-inf at 1, 0.
double inverse_sigmoid(double v) {
  if (v <= 0.0) return -kInf;
  if (v >= 1.0) return kInf;
  return (2.0 * v - 1.0) / (2.0 * std::sqrt(v * (1.0 - v)));
}

// ---- The colour of a sigmoid polynomial, and its derivatives -------------

// The quadrature reflectance_to_xyz uses for a smooth reflectance under D65
// (integrate_product: the CMF and D65 tables share the 5 nm breakpoints of
// 360-830 nm, split into 1 nm pieces of 3-point Gauss-Legendre), with each
// node's weight folded together with x-bar, y-bar, z-bar, D65, the white
// normalisation and the XYZ -> linear sRGB matrix. The colour of s is then
// sum_k w_k s(t_k), exactly as reflectance_to_xyz computes it up to rounding.
struct ColourQuadrature {
  std::vector<double> t;           // normalised wavelength of each node
  std::vector<double> wr, wg, wb;  // weights to linear sRGB
};

ColourQuadrature make_colour_quadrature() {
  const Spectrum d65 = *cie_illuminant("D65");
  const double white_y = integrate_product(d65, cie_y_bar(), kCieMinNm, kCieMaxNm);
  const Matrix3& m = linear_srgb().xyz_to_rgb_matrix();
  ColourQuadrature q;
  const double g = std::sqrt(0.6);
  const double offsets[3] = {-g, 0.0, g}, weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const int pieces = static_cast<int>(kCieMaxNm - kCieMinNm);  // 1 nm each
  for (int i = 0; i < pieces; ++i) {
    const double centre = kCieMinNm + i + 0.5;
    for (int k = 0; k < 3; ++k) {
      const double nm = centre + 0.5 * offsets[k];
      const double w = 0.5 * weights[k] * d65(nm) / white_y;
      const double x = w * cie_x_bar()(nm), y = w * cie_y_bar()(nm), z = w * cie_z_bar()(nm);
      q.t.push_back(normalised_wavelength(nm));
      q.wr.push_back(m.m[0][0] * x + m.m[0][1] * y + m.m[0][2] * z);
      q.wg.push_back(m.m[1][0] * x + m.m[1][1] * y + m.m[1][2] * z);
      q.wb.push_back(m.m[2][0] * x + m.m[2][1] * y + m.m[2][2] * z);
    }
  }
  return q;
}

const ColourQuadrature& colour_quadrature() {
  static const ColourQuadrature q = make_colour_quadrature();
  return q;
}

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

// The colour (linear sRGB) of the sigmoid polynomial c and its Jacobian
// d colour[i] / d c[j].
struct ColourAndJacobian {
  Vec3 colour{};
  Mat3 jacobian{};
};

ColourAndJacobian colour_of(const Vec3& c, const ColourQuadrature& q) {
  double f0 = 0, f1 = 0, f2 = 0;
  double j00 = 0, j01 = 0, j02 = 0, j10 = 0, j11 = 0, j12 = 0, j20 = 0, j21 = 0, j22 = 0;
  const std::size_t n = q.t.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = q.t[k];
    const double x = (c[0] * t + c[1]) * t + c[2];
    const double inv_q = 1.0 / std::sqrt(1.0 + x * x);
    const double s = 0.5 + 0.5 * x * inv_q;      // S(x); rounding near 0 is harmless here
    const double d2 = 0.5 * inv_q * inv_q * inv_q;  // S'(x) = 1 / (2 q^3): d s / d c2
    const double d1 = d2 * t, d0 = d1 * t;          // d s / d c1, d s / d c0
    const double wr = q.wr[k], wg = q.wg[k], wb = q.wb[k];
    f0 += wr * s, f1 += wg * s, f2 += wb * s;
    j00 += wr * d0, j01 += wr * d1, j02 += wr * d2;
    j10 += wg * d0, j11 += wg * d1, j12 += wg * d2;
    j20 += wb * d0, j21 += wb * d1, j22 += wb * d2;
  }
  return {{f0, f1, f2}, {{{j00, j01, j02}, {j10, j11, j12}, {j20, j21, j22}}}};
}

// Solves a x = b for a symmetric positive definite 3x3 a (Cholesky); nullopt
// if a is not numerically positive definite.
std::optional<Vec3> solve_spd(const Mat3& a, const Vec3& b) {
  const double l00 = a[0][0];
  if (!(l00 > 0.0)) return std::nullopt;
  const double r00 = std::sqrt(l00);
  const double r10 = a[1][0] / r00, r20 = a[2][0] / r00;
  const double l11 = a[1][1] - r10 * r10;
  if (!(l11 > 0.0)) return std::nullopt;
  const double r11 = std::sqrt(l11);
  const double r21 = (a[2][1] - r20 * r10) / r11;
  const double l22 = a[2][2] - r20 * r20 - r21 * r21;
  if (!(l22 > 0.0)) return std::nullopt;
  const double r22 = std::sqrt(l22);
  // Forward (L y = b), then backward (L^T x = y).
  const double y0 = b[0] / r00, y1 = (b[1] - r10 * y0) / r11, y2 = (b[2] - r20 * y0 - r21 * y1) / r22;
  const double x2 = y2 / r22, x1 = (y1 - r21 * x2) / r11, x0 = (y0 - r10 * x1 - r20 * x2) / r00;
  return Vec3{x0, x1, x2};
}

double max_abs_difference(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

double squared_distance(const Vec3& a, const Vec3& b) {
  const double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return d0 * d0 + d1 * d1 + d2 * d2;
}

// Result of one Levenberg-Marquardt solve.
struct Solve {
  Vec3 c;
  double error;  // max abs colour difference at c
  bool converged;
};

// Levenberg-Marquardt with Marquardt's diagonal scaling, from c towards the
// colour target, until every component is within tolerance, the damping gives
// up, or max_evaluations colour evaluations (also taken from budget, shared by
// a whole fit) are spent. An undamped step is Newton's for the square system.
Solve levenberg_marquardt(Vec3 c, const Vec3& target, double tolerance, int max_evaluations, int& budget,
                          const ColourQuadrature& q) {
  ColourAndJacobian cur = colour_of(c, q);
  --budget;
  double cost = squared_distance(cur.colour, target);
  double damping = 1e-6;
  for (int evaluation = 1; evaluation < max_evaluations && budget > 0; ++evaluation) {
    const double error = max_abs_difference(cur.colour, target);
    if (error < tolerance) return {c, error, true};
    // Normal equations: (J^T J + damping diag(J^T J)) delta = J^T (target - colour).
    const Mat3& j = cur.jacobian;
    const Vec3 r = {target[0] - cur.colour[0], target[1] - cur.colour[1], target[2] - cur.colour[2]};
    Mat3 a{};
    Vec3 g{};
    for (int u = 0; u < 3; ++u) {
      for (int v = 0; v < 3; ++v) a[u][v] = j[0][u] * j[0][v] + j[1][u] * j[1][v] + j[2][u] * j[2][v];
      g[u] = j[0][u] * r[0] + j[1][u] * r[1] + j[2][u] * r[2];
    }
    for (int u = 0; u < 3; ++u) a[u][u] *= 1.0 + damping;
    const std::optional<Vec3> delta = solve_spd(a, g);
    const Vec3 trial = delta ? Vec3{c[0] + (*delta)[0], c[1] + (*delta)[1], c[2] + (*delta)[2]} : c;
    bool accepted = false;
    if (delta && std::isfinite(trial[0]) && std::isfinite(trial[1]) && std::isfinite(trial[2])) {
      const ColourAndJacobian next = colour_of(trial, q);
      --budget;
      const double next_cost = squared_distance(next.colour, target);
      if (next_cost < cost) {
        c = trial, cur = next, cost = next_cost, accepted = true;
        damping = std::max(damping * 0.1, 1e-12);
      }
    }
    if (!accepted) {
      damping *= 10.0;
      if (damping > 1e8) break;
    }
  }
  const double error = max_abs_difference(cur.colour, target);
  return {c, error, error < tolerance};
}

constexpr double kTolerance = 1e-7;              // per linear sRGB component
constexpr double kContinuationTolerance = 1e-4;  // for the intermediate colours
constexpr int kEvaluationBudget = 60;            // colour evaluations per fit, ~12 us each

Vec3 fit(const Rgb& rgb) {
  const ColourQuadrature& q = colour_quadrature();
  const Vec3 target = {rgb.r, rgb.g, rgb.b};
  // Start from the grey of the same luminance (Y of linear sRGB), whose
  // solution is known, and walk along the straight line to the target in
  // steps that grow while the warm-started iteration converges and shrink
  // when it does not. The line stays inside the RGB cube. The first step
  // tries the target directly, which suffices for most colours.
  const Matrix3& m = linear_srgb().rgb_to_xyz_matrix();
  const double luminance = std::clamp(m.m[1][0] * rgb.r + m.m[1][1] * rgb.g + m.m[1][2] * rgb.b, 0.02, 0.98);
  Vec3 c = {0.0, 0.0, inverse_sigmoid(luminance)};
  int budget = kEvaluationBudget;
  const Vec3 start = colour_of(c, q).colour;  // the grey, as the quadrature sees it
  double t = 0.0, step = 1.0;
  while (t < 1.0 && step >= 1.0 / 1024.0 && budget > 0) {
    const double next_t = std::min(1.0, t + step);
    const Vec3 goal = {start[0] + next_t * (target[0] - start[0]), start[1] + next_t * (target[1] - start[1]),
                       start[2] + next_t * (target[2] - start[2])};
    const bool last = next_t == 1.0;
    const Solve s =
        levenberg_marquardt(c, goal, last ? kTolerance : kContinuationTolerance, last ? 40 : 12, budget, q);
    if (s.converged) {
      c = s.c, t = next_t, step *= 2.0;
    } else {
      step *= 0.25;
    }
  }
  if (t < 1.0) {
    // The walk stalled on a colour the model cannot reach: those within
    // ~4e-4 of white, since constant 1 itself comes out as (1.00025,
    // 0.99997, 0.99959) under the tabulated D65 (whose white point is not
    // exactly sRGB's). Polish what it reached against the target itself.
    int polish_budget = 30;
    c = levenberg_marquardt(c, target, kTolerance, polish_budget, polish_budget, q).c;
  }
  return c;
}

// ---- Validation ------------------------------------------------------------

void check_component(const char* name, double v, double hi, const char* what) {
  if (std::isfinite(v) && v >= 0.0 && v <= hi) return;
  std::ostringstream s;
  s << what << ": component " << name << " is " << v << ", expected a finite value "
    << (std::isinf(hi) ? ">= 0" : "in [0, 1]");
  throw std::invalid_argument(s.str());
}

void check_rgb(const Rgb& rgb, double hi, const char* what) {
  check_component("r", rgb.r, hi, what);
  check_component("g", rgb.g, hi, what);
  check_component("b", rgb.b, hi, what);
}

// ---- The spectrum node -----------------------------------------------------

enum class Kind { reflectance, unbounded, illuminant };

// scale * s(lambda) [* illuminant(lambda)], remembering the RGB it came from.
class SigmoidPolynomialNode final : public SpectrumNode {
 public:
  SigmoidPolynomialNode(SigmoidPolynomial p, double scale, Rgb rgb, Kind kind, std::optional<Spectrum> illuminant)
      : p_(p), scale_(scale), rgb_(rgb), kind_(kind), illuminant_(std::move(illuminant)) {}

  double eval(double nm) const override {
    const double v = scale_ * p_(nm);
    return illuminant_ ? v * (*illuminant_)(nm) : v;
  }
  double max_value() const override {
    const double v = scale_ * p_.max_value();
    return illuminant_ ? v * illuminant_->max_value() : v;
  }
  SpectralDomain domain() const override { return illuminant_ ? illuminant_->domain() : SpectralDomain{}; }
  void breakpoints(double lo, double hi, std::vector<double>& out) const override {
    // The held values outside the CIE range make kinks at its ends.
    for (double x : {kCieMinNm, kCieMaxNm})
      if (x >= lo && x <= hi) out.push_back(x);
    if (illuminant_)
      for (double x : illuminant_->breakpoints(lo, hi)) out.push_back(x);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "rgb(" << rgb_.r << ", " << rgb_.g << ", " << rgb_.b << ") upsampled";
    if (kind_ == Kind::unbounded) s << ", unbounded";
    if (kind_ == Kind::illuminant) s << " as an illuminant over CIE D65";
    s << " (Jakob-Hanika 2019)";
    return s.str();
  }

 private:
  SigmoidPolynomial p_;
  double scale_;
  Rgb rgb_;
  Kind kind_;
  std::optional<Spectrum> illuminant_;
};

// The upsampled unbounded spectrum of rgb as its parts (scale 0 for black).
struct Unbounded {
  SigmoidPolynomial p;
  double scale;
};

Unbounded fit_unbounded(const Rgb& rgb) {
  const double m = rgb.max_component();
  if (m == 0.0) return {{0.0, 0.0, -kInf}, 0.0};
  const double scale = 2.0 * m;
  return {fit_sigmoid_polynomial({rgb.r / scale, rgb.g / scale, rgb.b / scale}), scale};
}

}  // namespace

double SigmoidPolynomial::operator()(double nm) const {
  const double t = normalised_wavelength(nm);
  return sigmoid((c0 * t + c1) * t + c2);
}

double SigmoidPolynomial::max_value() const {
  // S is increasing, so the maximum is at the polynomial's: an end of the
  // range, or the vertex when it is a maximum inside it.
  double v = std::max((*this)(kCieMinNm), (*this)(kCieMaxNm));
  if (c0 < 0.0) {
    const double vertex_t = -c1 / (2.0 * c0);
    if (vertex_t > -1.0 && vertex_t < 1.0) v = std::max(v, sigmoid((c0 * vertex_t + c1) * vertex_t + c2));
  }
  return v;
}

SigmoidPolynomial fit_sigmoid_polynomial(const Rgb& rgb) {
  check_rgb(rgb, 1.0, "fit_sigmoid_polynomial");
  if (rgb.r == rgb.g && rgb.g == rgb.b) return {0.0, 0.0, inverse_sigmoid(rgb.r)};
  const Vec3 c = fit(rgb);
  return {c[0], c[1], c[2]};
}

Spectrum rgb_reflectance_spectrum(const Rgb& rgb) {
  check_rgb(rgb, 1.0, "rgb_reflectance_spectrum");
  return Spectrum(
      std::make_shared<SigmoidPolynomialNode>(fit_sigmoid_polynomial(rgb), 1.0, rgb, Kind::reflectance, std::nullopt));
}

Spectrum rgb_unbounded_spectrum(const Rgb& rgb) {
  check_rgb(rgb, kInf, "rgb_unbounded_spectrum");
  const Unbounded u = fit_unbounded(rgb);
  return Spectrum(std::make_shared<SigmoidPolynomialNode>(u.p, u.scale, rgb, Kind::unbounded, std::nullopt));
}

Spectrum rgb_illuminant_spectrum(const Rgb& rgb) {
  check_rgb(rgb, kInf, "rgb_illuminant_spectrum");
  // D65 scaled to unit luminance, so that white (1, 1, 1) has Y = 1.
  static const Spectrum d65 = [] {
    const Spectrum s = *cie_illuminant("D65");
    return s * (1.0 / integrate_product(s, cie_y_bar(), kCieMinNm, kCieMaxNm));
  }();
  const Unbounded u = fit_unbounded(rgb);
  return Spectrum(std::make_shared<SigmoidPolynomialNode>(u.p, u.scale, rgb, Kind::illuminant, d65));
}

}  // namespace candela
