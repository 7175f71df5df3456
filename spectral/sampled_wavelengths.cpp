#include "spectral/sampled_wavelengths.h"

#include <cmath>
#include <stdexcept>

namespace candela {
namespace {

// sech^2(a (lambda - mu)) has most of its mass where V(lambda) and the CMFs
// are large, and heavy enough tails that x-bar's blue lobe and the deep red
// keep a finite weight. mu and a are a fit to x-bar + y-bar + z-bar; the
// normalisation below is exact, so the pdf is exact whatever they are.
constexpr double kMu = 538.0;
constexpr double kA = 0.0072;

double tanh_at(double nm) { return std::tanh(kA * (nm - kMu)); }

}  // namespace

double visible_wavelength_pdf(double lambda_nm) {
  if (lambda_nm < kLambdaMin || lambda_nm > kLambdaMax) return 0.0;
  const double norm = kA / (tanh_at(kLambdaMax) - tanh_at(kLambdaMin));
  const double c = std::cosh(kA * (lambda_nm - kMu));
  return norm / (c * c);
}

namespace {

// The constants of the sech^2 lobe over [kLambdaMin, kLambdaMax], computed once.
struct VisibleLobe {
  double t0 = tanh_at(kLambdaMin), t1 = tanh_at(kLambdaMax);
  double norm = kA / (t1 - t0);
};
const VisibleLobe& visible_lobe() {
  static const VisibleLobe lobe;
  return lobe;
}

// The inverse cdf at u, with s = tanh(kA (nm - kMu)) as a by-product.
double sample_visible_wavelength(double u, const VisibleLobe& lobe, double& s) {
  s = lobe.t0 + u * (lobe.t1 - lobe.t0);
  // atanh(s) = log((1 + s) / (1 - s)) / 2: |s| <= tanh(kA (kLambdaMax - kMu)) < 0.98, so the
  // quotient is well conditioned and the absolute error stays ~1e-16 (~1e-14 nm).
  const double nm = kMu + std::log((1.0 + s) / (1.0 - s)) * (0.5 / kA);
  // As fmin(fmax(nm, min), max), NaN included, without the library calls.
  return !(nm >= kLambdaMin) ? kLambdaMin : (nm > kLambdaMax ? kLambdaMax : nm);
}

}  // namespace

double visible_wavelength_cdf(double lambda_nm) {
  if (!(lambda_nm > kLambdaMin)) return 0.0;
  if (lambda_nm >= kLambdaMax) return 1.0;
  const VisibleLobe& lobe = visible_lobe();
  return (tanh_at(lambda_nm) - lobe.t0) / (lobe.t1 - lobe.t0);
}

double sample_visible_wavelength(double u) {
  double s;
  return sample_visible_wavelength(u, visible_lobe(), s);
}

namespace {
// The i-th stratum of a hero sample: u shifted by i/N, wrapped to [0, 1).
double stratum(double u, int i) {
  double ui = u + static_cast<double>(i) / SampledWavelengths::kSize;
  return ui >= 1.0 ? ui - 1.0 : ui;
}
}  // namespace

SampledWavelengths SampledWavelengths::sample_uniform(double u, double lo, double hi) {
  SampledWavelengths w;
  const float pdf = static_cast<float>(1.0 / (hi - lo));
  for (int i = 0; i < kSize; ++i) {
    w.lambda_[i] = static_cast<float>(lo + stratum(u, i) * (hi - lo));
    w.pdf_[i] = pdf;
  }
  return w;
}

SampledWavelengths SampledWavelengths::sample_visible(double u) {
  const VisibleLobe& lobe = visible_lobe();
  SampledWavelengths w;
  for (int i = 0; i < kSize; ++i) {
    double s;
    const double nm = sample_visible_wavelength(stratum(u, i), lobe, s);
    w.lambda_[i] = static_cast<float>(nm);
    // visible_wavelength_pdf(nm) = norm / cosh^2(kA (nm - kMu)) = norm (1 - s^2), without the
    // hyperbolic functions (to rounding); at a clamped end, from the definition.
    w.pdf_[i] = static_cast<float>(nm > kLambdaMin && nm < kLambdaMax ? lobe.norm * ((1.0 - s) * (1.0 + s))
                                                                       : visible_wavelength_pdf(nm));
  }
  return w;
}

SampledWavelengths SampledWavelengths::sample(WavelengthStrategy strategy, double u) {
  switch (strategy) {
    case WavelengthStrategy::uniform: return sample_uniform(u);
    case WavelengthStrategy::visible: return sample_visible(u);
    case WavelengthStrategy::adaptive: break;
  }
  throw std::invalid_argument("adaptive wavelength sampling needs the scene's WavelengthDistribution");
}

SampledWavelengths SampledWavelengths::from_samples(const std::array<float, kSize>& lambda,
                                                    const std::array<float, kSize>& pdf) {
  SampledWavelengths w;
  w.lambda_ = lambda;
  w.pdf_ = pdf;
  return w;
}

void SampledWavelengths::terminate_secondary() {
  if (secondary_terminated()) return;
  for (int i = 1; i < kSize; ++i) pdf_[i] = 0.0f;
  pdf_[0] /= static_cast<float>(kSize);
}

bool SampledWavelengths::secondary_terminated() const {
  for (int i = 1; i < kSize; ++i)
    if (pdf_[i] != 0.0f) return false;
  return true;
}

}  // namespace candela
