#pragma once
// SampledWavelengths: the wavelengths one path carries and the pdf (per nm)
// with which each was drawn. The first is the hero wavelength; the others are
// placed at equal spacing after it in the sampling domain's primary sample
// space (hero wavelength sampling, Wilkie et al. 2014), so each one is, on its
// own, distributed with the strategy's pdf.
//
// Estimator: (1/N) * sum_i f(lambda_i) / pdf_i over the i with pdf_i > 0.
// After terminate_secondary() only the hero remains, with its pdf divided by
// N so that the same estimator stays unbiased.

#include <array>

#include "spectral/sampled_spectrum.h"
#include "spectral/wavelength_range.h"

namespace candela {

enum class WavelengthStrategy {
  uniform,   // uniform over [kLambdaMin, kLambdaMax]
  visible,   // importance sampling of the visible range (see visible_wavelength_pdf)
  adaptive,  // adapted to a scene's lights: needs a WavelengthDistribution (wavelength_distribution.h)
};

class SampledWavelengths {
 public:
  static constexpr int kSize = kSpectrumSamples;

  // u in [0, 1): one uniform number; the companions are stratified from it.
  // uniform or visible; adaptive throws std::invalid_argument (it needs the
  // scene's WavelengthDistribution, which draws its own).
  static SampledWavelengths sample(WavelengthStrategy strategy, double u);
  static SampledWavelengths sample_uniform(double u, double lo = kLambdaMin, double hi = kLambdaMax);
  static SampledWavelengths sample_visible(double u);
  // Wavelengths drawn elsewhere (WavelengthDistribution), each with the
  // density it was drawn from.
  static SampledWavelengths from_samples(const std::array<float, kSize>& lambda, const std::array<float, kSize>& pdf);

  float operator[](int i) const { return lambda_[i]; }
  float pdf(int i) const { return pdf_[i]; }
  SampledSpectrum pdf() const { return SampledSpectrum(pdf_); }

  // Keeps only the hero wavelength (a wavelength-dependent event such as
  // dispersion happened). Idempotent.
  void terminate_secondary();
  bool secondary_terminated() const;

 private:
  std::array<float, kSize> lambda_{};
  std::array<float, kSize> pdf_{};
};

// The importance density used by WavelengthStrategy::visible: a sech^2 lobe
// centred in the visible range, normalised exactly over [kLambdaMin, kLambdaMax].
double visible_wavelength_pdf(double lambda_nm);
// Its cumulative distribution (0 below the range, 1 above), exact.
double visible_wavelength_cdf(double lambda_nm);
// Inverse of its cumulative distribution: u in [0, 1] -> nm.
double sample_visible_wavelength(double u);

}  // namespace candela
