#include "spectral/wavelength_distribution.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"
#include "spectral/wavelength_range.h"

namespace candela {

WavelengthStrategy parse_wavelength_strategy(const std::string& text, const std::string& where) {
  if (text == "adaptive") return WavelengthStrategy::adaptive;
  if (text == "visible") return WavelengthStrategy::visible;
  if (text == "uniform") return WavelengthStrategy::uniform;
  throw std::invalid_argument(where + ": expected adaptive, visible or uniform, got '" + text + "'");
}

std::string to_string(WavelengthStrategy strategy) {
  switch (strategy) {
    case WavelengthStrategy::uniform: return "uniform";
    case WavelengthStrategy::visible: return "visible";
    case WavelengthStrategy::adaptive: return "adaptive";
  }
  return "unknown";
}

struct WavelengthDistribution::Table {
  std::vector<double> edges;    // bins + 1, increasing, float-representable, kLambdaMin .. kLambdaMax
  std::vector<double> cdf;      // bins + 1: cdf at each edge, 0 .. 1
  std::vector<double> density;  // bins: the constant density in each bin, per nm
  std::vector<double> emitter_shares;
  std::vector<std::string> emitter_names;
  double visible_share = kDefaultVisibleShare;
  // The relative variance per sample of the lights' luminance with this density and with the lobe.
  double luminance_variance = 0.0, visible_luminance_variance = 0.0;
};

namespace {

// The target before normalisation: sum_l w_l S_l(nm) (x-bar + y-bar + z-bar)(nm).
struct Target {
  std::vector<Spectrum> spectra;
  std::vector<double> weights;
  double operator()(double nm) const {
    const double c = cie_x_bar()(nm) + cie_y_bar()(nm) + cie_z_bar()(nm);
    if (!(c > 0.0)) return 0.0;
    double s = 0.0;
    for (std::size_t l = 0; l < spectra.size(); ++l) {
      const double v = spectra[l](nm);
      if (v > 0.0 && std::isfinite(v)) s += weights[l] * v;  // negative or NaN emission: no weight
    }
    return s * c;
  }
};

// 3-point Gauss-Legendre over [a, b]: exact for the product of two functions linear on the bin.
template <class F>
double gauss3(const F& f, double a, double b) {
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  const double d = h * 0.7745966692414834;  // sqrt(3/5)
  return h * ((5.0 / 9.0) * (f(m - d) + f(m + d)) + (8.0 / 9.0) * f(m));
}

double to_float_grid(double nm) { return static_cast<double>(static_cast<float>(nm)); }

// Narrowest bin the refinement makes: well under the 0.0106 nm step a 0.01 nm FWHM line's sigma/4 would need,
// and above float resolution at 830 nm (6e-5 nm) so that every edge stays distinct after rounding.
constexpr double kMinBinNm = 2.5e-4;
// A bin is split while the target's variation across it, times its width, exceeds this share of the total.
constexpr double kSplitTolerance = 1e-4;

// Bisects [a, b] into out (which ends at a) while the target varies too much across it.
void refine(const Target& g, double a, double ga, double b, double gb, double total, int depth,
            std::vector<double>& out) {
  const double m = to_float_grid(0.5 * (a + b));
  if (depth > 0 && b - a > 2.0 * kMinBinNm && m > a && m < b) {
    const double gm = g(m);
    if ((std::abs(gm - ga) + std::abs(gb - gm)) * (b - a) > kSplitTolerance * total) {
      refine(g, a, ga, m, gm, total, depth - 1, out);
      refine(g, m, gm, b, gb, total, depth - 1, out);
      return;
    }
  }
  out.push_back(b);
}

}  // namespace

WavelengthDistribution::WavelengthDistribution() = default;

WavelengthDistribution WavelengthDistribution::uniform() {
  WavelengthDistribution d;
  d.strategy_ = d.requested_ = WavelengthStrategy::uniform;
  return d;
}

WavelengthDistribution WavelengthDistribution::visible() { return {}; }

WavelengthDistribution WavelengthDistribution::adapted(const std::vector<WavelengthEmitter>& emitters,
                                                       double visible_share) {
  if (!(visible_share > 0.0 && visible_share <= 1.0)) {
    std::ostringstream s;
    s << "visible share of the adaptive wavelength distribution is " << visible_share << ", expected 0 < a <= 1";
    throw std::invalid_argument(s.str());
  }
  WavelengthDistribution d;
  d.requested_ = WavelengthStrategy::adaptive;

  // Each usable emitter's weight: its power over the integral of its spectrum.
  Target g;
  std::vector<std::size_t> used;
  for (std::size_t l = 0; l < emitters.size(); ++l) {
    const auto& e = emitters[l];
    if (!(std::isfinite(e.radiant_power) && e.radiant_power > 0.0)) continue;
    const double integral = integrate(e.spectrum, kLambdaMin, kLambdaMax);
    if (!(std::isfinite(integral) && integral > 0.0)) continue;
    g.spectra.push_back(e.spectrum);
    g.weights.push_back(e.radiant_power / integral);
    used.push_back(l);
  }
  if (used.empty()) return d;  // visible, as requested_ records

  // The base grid: 1 nm, every breakpoint of the emitters and of the matching functions.
  std::vector<double> nodes;
  for (int k = 0; k <= static_cast<int>(kLambdaMax - kLambdaMin); ++k) nodes.push_back(kLambdaMin + k);
  for (const auto& s : g.spectra)
    for (double x : s.breakpoints(kLambdaMin, kLambdaMax)) nodes.push_back(x);
  for (const Spectrum* s : {&cie_x_bar(), &cie_y_bar(), &cie_z_bar()})
    for (double x : s->breakpoints(kLambdaMin, kLambdaMax)) nodes.push_back(x);
  for (double& x : nodes) x = to_float_grid(std::clamp(x, kLambdaMin, kLambdaMax));
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());

  double total = 0.0;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) total += gauss3(g, nodes[k], nodes[k + 1]);
  if (!(std::isfinite(total) && total > 0.0)) return d;  // the lights emit nothing the observer sees

  auto table = std::make_shared<Table>();
  table->visible_share = visible_share;
  std::vector<double>& edges = table->edges;
  edges.push_back(nodes.front());
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
    refine(g, nodes[k], g(nodes[k]), nodes[k + 1], g(nodes[k + 1]), total, 24, edges);

  // Masses: the target's quadrature and the lobe's exact mass, mixed.
  const std::size_t n = edges.size() - 1;
  std::vector<double> scene_mass(n);
  double scene_total = 0.0;
  for (std::size_t k = 0; k < n; ++k) scene_total += scene_mass[k] = gauss3(g, edges[k], edges[k + 1]);
  table->cdf.assign(n + 1, 0.0);
  std::vector<double> mass(n);
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double lobe = visible_wavelength_cdf(edges[k + 1]) - visible_wavelength_cdf(edges[k]);
    mass[k] = (1.0 - visible_share) * scene_mass[k] / scene_total + visible_share * lobe;
    sum += mass[k];
  }
  table->density.resize(n);
  double c = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mass[k] /= sum;
    table->density[k] = mass[k] / (edges[k + 1] - edges[k]);
    c += mass[k];
    table->cdf[k + 1] = c;
  }
  table->cdf[n] = 1.0;

  // Each emitter's share of the scene part.
  table->emitter_shares.assign(emitters.size(), 0.0);
  table->emitter_names.resize(emitters.size());
  for (std::size_t l = 0; l < emitters.size(); ++l) table->emitter_names[l] = emitters[l].name;
  for (std::size_t i = 0; i < used.size(); ++i) {
    Target one;
    one.spectra = {g.spectra[i]};
    one.weights = {g.weights[i]};
    double m = 0.0;
    for (std::size_t k = 0; k < n; ++k) m += gauss3(one, edges[k], edges[k + 1]);
    table->emitter_shares[used[i]] = m / scene_total;
  }

  d.strategy_ = WavelengthStrategy::adaptive;
  d.table_ = table;

  // The defensive choice: the relative variance per sample of the luminance (y-bar) of the lights' summed emission,
  // hero and companions as sample() draws them, by deterministic quadrature over u, for this density and for the
  // lobe. Where the lobe does better (broadband light: D65 x (x-bar + y-bar + z-bar) puts more samples in the blue
  // than luminance needs), the scene gets the lobe.
  Target luminance = g;
  const auto relative_variance = [&](const WavelengthDistribution& w) {
    constexpr int m = 8192;
    double s = 0.0, s2 = 0.0;
    for (int k = 0; k < m; ++k) {
      const SampledWavelengths l = w.sample((k + 0.5) / m);
      double x = 0.0;
      for (int i = 0; i < SampledWavelengths::kSize; ++i) {
        double e = 0.0;
        for (std::size_t j = 0; j < luminance.spectra.size(); ++j) {
          const double v = luminance.spectra[j](l[i]);
          if (v > 0.0 && std::isfinite(v)) e += luminance.weights[j] * v;
        }
        x += e * cie_y_bar()(l[i]) / l.pdf(i);
      }
      x /= SampledWavelengths::kSize;
      s += x;
      s2 += x * x;
    }
    s /= m;
    return s > 0.0 ? std::max(0.0, s2 / m - s * s) / (s * s) : 0.0;
  };
  table->luminance_variance = relative_variance(d);
  table->visible_luminance_variance = relative_variance(WavelengthDistribution::visible());
  if (!(table->luminance_variance < table->visible_luminance_variance)) {
    WavelengthDistribution v;
    v.requested_ = WavelengthStrategy::adaptive;
    v.table_ = std::move(table);  // kept for describe(); strategy_ stays visible
    return v;
  }
  return d;
}

double WavelengthDistribution::inverse_cdf(double u) const {
  switch (strategy_) {
    case WavelengthStrategy::uniform: return kLambdaMin + std::clamp(u, 0.0, 1.0) * (kLambdaMax - kLambdaMin);
    case WavelengthStrategy::visible: return sample_visible_wavelength(u);
    case WavelengthStrategy::adaptive: break;
  }
  const Table& t = *table_;
  const std::size_t n = t.density.size();
  // The bin k with cdf[k] <= u < cdf[k + 1] (the last bin for u >= 1, the first for u <= 0 or NaN).
  std::size_t k = static_cast<std::size_t>(std::upper_bound(t.cdf.begin(), t.cdf.end(), u) - t.cdf.begin());
  k = k == 0 ? 0 : std::min(k - 1, n - 1);
  const double x = t.edges[k] + (u - t.cdf[k]) / t.density[k];
  return !(x >= t.edges[k]) ? t.edges[k] : std::min(x, t.edges[k + 1]);
}

SampledWavelengths WavelengthDistribution::sample(double u) const {
  switch (strategy_) {
    case WavelengthStrategy::uniform: return SampledWavelengths::sample_uniform(u);
    case WavelengthStrategy::visible: return SampledWavelengths::sample_visible(u);
    case WavelengthStrategy::adaptive: break;
  }
  const Table& t = *table_;
  const std::size_t n = t.density.size();
  std::array<float, SampledWavelengths::kSize> lambda{}, pdf{};
  for (int i = 0; i < SampledWavelengths::kSize; ++i) {
    double ui = u + static_cast<double>(i) / SampledWavelengths::kSize;
    if (ui >= 1.0) ui -= 1.0;
    std::size_t k = static_cast<std::size_t>(std::upper_bound(t.cdf.begin(), t.cdf.end(), ui) - t.cdf.begin());
    k = k == 0 ? 0 : std::min(k - 1, n - 1);
    const double x = t.edges[k] + (ui - t.cdf[k]) / t.density[k];
    // The edges are floats, so the rounded wavelength stays in [edges[k], edges[k + 1]]; one rounded up onto the
    // upper edge moves down by one float, so that pdf() at it reads bin k, the density it was drawn from.
    float nm = static_cast<float>(!(x >= t.edges[k]) ? t.edges[k] : std::min(x, t.edges[k + 1]));
    if (nm >= static_cast<float>(t.edges[k + 1])) nm = std::nextafter(static_cast<float>(t.edges[k + 1]), 0.0f);
    lambda[i] = nm;
    pdf[i] = static_cast<float>(t.density[k]);
  }
  return SampledWavelengths::from_samples(lambda, pdf);
}

double WavelengthDistribution::pdf(double nm) const {
  if (!(nm >= kLambdaMin && nm <= kLambdaMax)) return 0.0;
  switch (strategy_) {
    case WavelengthStrategy::uniform: return 1.0 / (kLambdaMax - kLambdaMin);
    case WavelengthStrategy::visible: return visible_wavelength_pdf(nm);
    case WavelengthStrategy::adaptive: break;
  }
  const Table& t = *table_;
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(t.edges.begin(), t.edges.end(), nm) - t.edges.begin());
  return t.density[std::min(k == 0 ? 0 : k - 1, t.density.size() - 1)];
}

double WavelengthDistribution::cdf(double nm) const {
  if (!(nm > kLambdaMin)) return 0.0;
  if (nm >= kLambdaMax) return 1.0;
  switch (strategy_) {
    case WavelengthStrategy::uniform: return (nm - kLambdaMin) / (kLambdaMax - kLambdaMin);
    case WavelengthStrategy::visible: return visible_wavelength_cdf(nm);
    case WavelengthStrategy::adaptive: break;
  }
  const Table& t = *table_;
  const std::size_t k =
      std::min(static_cast<std::size_t>(std::upper_bound(t.edges.begin(), t.edges.end(), nm) - t.edges.begin()) - 1,
               t.density.size() - 1);
  return std::min(1.0, t.cdf[k] + (nm - t.edges[k]) * t.density[k]);
}

double WavelengthDistribution::visible_share() const {
  switch (strategy_) {
    case WavelengthStrategy::uniform: return 0.0;
    case WavelengthStrategy::visible: return 1.0;
    case WavelengthStrategy::adaptive: break;
  }
  return table_->visible_share;
}

std::size_t WavelengthDistribution::bins() const { return in_use() ? table_->density.size() : 0; }

const std::vector<double>& WavelengthDistribution::edges() const {
  static const std::vector<double> kNone;
  return in_use() ? table_->edges : kNone;
}

const std::vector<double>& WavelengthDistribution::emitter_shares() const {
  static const std::vector<double> kNone;
  return in_use() ? table_->emitter_shares : kNone;
}

std::string WavelengthDistribution::describe() const {
  std::ostringstream s;
  switch (strategy_) {
    case WavelengthStrategy::uniform:
      s << "uniform over " << kLambdaMin << "-" << kLambdaMax << " nm";
      return s.str();
    case WavelengthStrategy::visible:
      s << "visible: the fixed sech^2 lobe over " << kLambdaMin << "-" << kLambdaMax << " nm";
      if (requested_ == WavelengthStrategy::adaptive && table_) {
        s << std::setprecision(3) << " (adaptive asked for; the lobe estimates the lights' luminance better: relative "
          << "variance per sample " << table_->visible_luminance_variance << " vs " << table_->luminance_variance << ")";
      } else if (requested_ == WavelengthStrategy::adaptive) {
        s << " (adaptive asked for, but no light emits in the range)";
      }
      return s.str();
    case WavelengthStrategy::adaptive: break;
  }
  const Table& t = *table_;
  s << std::setprecision(3) << "adaptive: " << 100.0 * (1.0 - t.visible_share)
    << " % in proportion to the lights' emission times x-bar+y-bar+z-bar (";
  bool first = true;
  for (std::size_t l = 0; l < t.emitter_shares.size(); ++l) {
    s << (first ? "" : "; ") << "light " << l;
    if (!t.emitter_names[l].empty()) s << " '" << t.emitter_names[l] << "'";
    s << " " << 100.0 * t.emitter_shares[l] << " %";
    first = false;
  }
  s << "), " << 100.0 * t.visible_share << " % the visible lobe; " << t.density.size()
    << " bins; relative variance per sample of the lights' luminance " << t.luminance_variance << " (the lobe: "
    << t.visible_luminance_variance << ")";
  return s.str();
}

}  // namespace candela
