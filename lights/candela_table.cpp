#include "lights/candela_table.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace candela {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kAngleTolerance = 1e-6;  // degrees: angles closer than this are the same plane

double wrap_degrees(double c) {
  double w = std::fmod(c, 360.0);
  if (w < 0.0) w += 360.0;
  if (w > 360.0 - kAngleTolerance) w = 0.0;
  return w;
}

bool same_angle(double a, double b) { return std::abs(a - b) <= kAngleTolerance; }

void require_increasing(const std::vector<double>& v, const char* what) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      throw std::invalid_argument(std::string(what) + " must be strictly increasing (" + std::to_string(v[i - 1]) +
                                  " then " + std::to_string(v[i]) + ")");
}

// Index k of the interval [v[k], v[k+1]] containing x (clamped to the ends).
std::size_t interval(const std::vector<double>& v, double x) {
  const auto it = std::upper_bound(v.begin(), v.end(), x);
  const std::ptrdiff_t k = (it - v.begin()) - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(v.size()) - 2));
}

}  // namespace

const char* to_string(CPlaneSymmetry symmetry) {
  switch (symmetry) {
    case CPlaneSymmetry::rotational: return "rotationally symmetric";
    case CPlaneSymmetry::quadrant: return "symmetric in each quadrant (C 0-90 given)";
    case CPlaneSymmetry::plane_c0_c180: return "symmetric about the C0-C180 plane";
    case CPlaneSymmetry::plane_c90_c270: return "symmetric about the C90-C270 plane";
    case CPlaneSymmetry::none: return "no symmetry (C 0-360 given)";
  }
  return "?";
}

CandelaTable::CandelaTable(std::vector<double> c_deg, std::vector<double> gamma_deg, std::vector<double> candela)
    : c_(std::move(c_deg)), gamma_(std::move(gamma_deg)), cd_(std::move(candela)) {
  if (c_.size() < 2 || gamma_.size() < 2)
    throw std::invalid_argument("a candela table needs at least two C planes and two gamma angles");
  if (cd_.size() != c_.size() * gamma_.size())
    throw std::invalid_argument("a candela table needs " + std::to_string(c_.size() * gamma_.size()) +
                                " values, got " + std::to_string(cd_.size()));
  if (c_.front() != 0.0 || c_.back() != 360.0)
    throw std::invalid_argument("the C planes of a full candela table must run from 0 to 360 degrees");
  require_increasing(c_, "C angles");
  require_increasing(gamma_, "gamma angles");
  if (!(gamma_.front() >= 0.0 && gamma_.back() <= 180.0))
    throw std::invalid_argument("gamma angles must lie within [0, 180] degrees");
  for (const double v : cd_)
    if (!(std::isfinite(v) && v >= 0.0))
      throw std::invalid_argument("candela values must be finite and non-negative, got " + std::to_string(v));
  for (std::size_t i = 0; i + 1 < c_.size(); ++i)
    for (std::size_t j = 0; j + 1 < gamma_.size(); ++j) flux_ += cell_flux(i, j);
}

CandelaTable CandelaTable::from_planes(CPlaneSymmetry symmetry, const std::vector<double>& c_deg,
                                       std::vector<double> gamma_deg, const std::vector<double>& candela) {
  const std::size_t ng = gamma_deg.size();
  if (c_deg.empty() || ng == 0 || candela.size() != c_deg.size() * ng)
    throw std::invalid_argument("measured planes: need " + std::to_string(c_deg.size() * ng) +
                                " candela values, got " + std::to_string(candela.size()));
  std::vector<double> wrapped;
  for (const double c : c_deg) {
    if (!std::isfinite(c)) throw std::invalid_argument("C angles must be finite");
    wrapped.push_back(wrap_degrees(c));
  }
  const auto has = [&](double a) {
    return std::any_of(wrapped.begin(), wrapped.end(), [&](double w) { return same_angle(w, a); });
  };
  const auto all_within = [&](double lo, double hi) {
    return std::all_of(wrapped.begin(), wrapped.end(),
                       [&](double w) { return w >= lo - kAngleTolerance && w <= hi + kAngleTolerance; });
  };

  // (angle, source plane); direct images first so that a coincident mirror
  // image never replaces a measured plane.
  std::vector<std::pair<double, std::size_t>> planes;
  for (std::size_t k = 0; k < wrapped.size(); ++k) planes.emplace_back(wrapped[k], k);
  switch (symmetry) {
    case CPlaneSymmetry::rotational:
      if (wrapped.size() != 1) throw std::invalid_argument("a rotationally symmetric table has exactly one plane");
      planes = {{0.0, 0}};
      break;
    case CPlaneSymmetry::quadrant:
      if (!(has(0.0) && has(90.0) && all_within(0.0, 90.0)))
        throw std::invalid_argument("quadrant symmetry needs C planes spanning exactly 0..90 degrees");
      for (std::size_t k = 0; k < wrapped.size(); ++k) {
        planes.emplace_back(wrap_degrees(180.0 - wrapped[k]), k);
        planes.emplace_back(wrap_degrees(180.0 + wrapped[k]), k);
        planes.emplace_back(wrap_degrees(360.0 - wrapped[k]), k);
      }
      break;
    case CPlaneSymmetry::plane_c0_c180:
      if (!(has(0.0) && has(180.0) && all_within(0.0, 180.0)))
        throw std::invalid_argument("symmetry about the C0-C180 plane needs C planes spanning exactly 0..180 degrees");
      for (std::size_t k = 0; k < wrapped.size(); ++k) planes.emplace_back(wrap_degrees(360.0 - wrapped[k]), k);
      break;
    case CPlaneSymmetry::plane_c90_c270: {
      const bool back_half = all_within(90.0, 270.0);  // LM-63: 90..270
      const bool front_half = std::all_of(wrapped.begin(), wrapped.end(), [](double w) {
        return w <= 90.0 + kAngleTolerance || w >= 270.0 - kAngleTolerance;
      });  // EULUMDAT Isym 3: 270..360..90
      if (!(has(90.0) && has(270.0) && (back_half || front_half)))
        throw std::invalid_argument(
            "symmetry about the C90-C270 plane needs the C planes of one side, from 90 to 270 degrees");
      for (std::size_t k = 0; k < wrapped.size(); ++k) planes.emplace_back(wrap_degrees(180.0 - wrapped[k]), k);
      break;
    }
    case CPlaneSymmetry::none:
      if (!has(0.0)) throw std::invalid_argument("a table without symmetry needs a C = 0 plane");
      break;
  }
  std::stable_sort(planes.begin(), planes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> c;
  std::vector<double> cd;
  std::size_t first_source = 0;
  for (const auto& [angle, source] : planes) {
    if (!c.empty() && same_angle(c.back(), angle)) continue;
    if (c.empty()) first_source = source;
    c.push_back(angle);
    cd.insert(cd.end(), candela.begin() + static_cast<std::ptrdiff_t>(source * ng),
              candela.begin() + static_cast<std::ptrdiff_t>((source + 1) * ng));
  }
  if (c.front() != 0.0) throw std::invalid_argument("the expanded C planes do not start at 0 degrees");
  c.push_back(360.0);
  cd.insert(cd.end(), candela.begin() + static_cast<std::ptrdiff_t>(first_source * ng),
            candela.begin() + static_cast<std::ptrdiff_t>((first_source + 1) * ng));
  return CandelaTable(std::move(c), std::move(gamma_deg), std::move(cd));
}

double CandelaTable::intensity(double c_deg, double gamma_deg) const {
  if (!(gamma_deg >= gamma_.front() && gamma_deg <= gamma_.back())) return 0.0;
  const double c = wrap_degrees(c_deg);
  const std::size_t i = interval(c_, c), j = interval(gamma_, gamma_deg);
  const double tc = std::clamp((c - c_[i]) / (c_[i + 1] - c_[i]), 0.0, 1.0);
  const double tg = std::clamp((gamma_deg - gamma_[j]) / (gamma_[j + 1] - gamma_[j]), 0.0, 1.0);
  const double a = value(i, j) + tg * (value(i, j + 1) - value(i, j));
  const double b = value(i + 1, j) + tg * (value(i + 1, j + 1) - value(i + 1, j));
  return a + tc * (b - a);
}

double CandelaTable::cell_flux(std::size_t i, std::size_t j) const {
  // Averaging over C (the interpolant is linear in C) leaves
  // I(g) = I0 + (I1 - I0) (g - g0) / dg, and
  //   int_g0^g1 sin g dg            = cos g0 - cos g1
  //   int_g0^g1 (g - g0) sin g dg   = sin g1 - sin g0 - dg cos g1.
  const double dc = (c_[i + 1] - c_[i]) * kDegree;
  const double g0 = gamma_[j] * kDegree, g1 = gamma_[j + 1] * kDegree, dg = g1 - g0;
  const double i0 = 0.5 * (value(i, j) + value(i + 1, j));
  const double i1 = 0.5 * (value(i, j + 1) + value(i + 1, j + 1));
  const double a = std::cos(g0) - std::cos(g1);
  const double b = std::sin(g1) - std::sin(g0) - dg * std::cos(g1);
  return dc * (i0 * a + (i1 - i0) / dg * b);
}

double CandelaTable::max_intensity() const { return *std::max_element(cd_.begin(), cd_.end()); }

CandelaTable CandelaTable::scaled(double factor) const {
  if (!(std::isfinite(factor) && factor >= 0.0))
    throw std::invalid_argument("a candela table's scale must be finite and non-negative");
  std::vector<double> cd = cd_;
  for (double& v : cd) v *= factor;
  return CandelaTable(c_, gamma_, std::move(cd));
}

}  // namespace candela
