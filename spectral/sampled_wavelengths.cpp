#include "spectral/sampled_wavelengths.h"

#include <cmath>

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

double sample_visible_wavelength(double u) {
  const double t0 = tanh_at(kLambdaMin), t1 = tanh_at(kLambdaMax);
  const double nm = kMu + std::atanh(t0 + u * (t1 - t0)) / kA;
  return std::fmin(std::fmax(nm, kLambdaMin), kLambdaMax);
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
  SampledWavelengths w;
  for (int i = 0; i < kSize; ++i) {
    const double nm = sample_visible_wavelength(stratum(u, i));
    w.lambda_[i] = static_cast<float>(nm);
    w.pdf_[i] = static_cast<float>(visible_wavelength_pdf(nm));
  }
  return w;
}

SampledWavelengths SampledWavelengths::sample(WavelengthStrategy strategy, double u) {
  return strategy == WavelengthStrategy::uniform ? sample_uniform(u) : sample_visible(u);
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
