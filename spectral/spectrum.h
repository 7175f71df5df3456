#pragma once
// Spectrum: an immutable spectral function of wavelength (nm), cheap to copy.
// The factories for each kind live in their own headers (constant below,
// tabulated_spectrum.h, blackbody.h, line_spectrum.h, cie_illuminants.h,
// rgb_to_spectrum.h); arithmetic builds sums, products and scaled spectra.
//
// Units are the caller's: a Spectrum is "per nm" when it is a spectral density
// (W m^-2 sr^-1 nm^-1 for a radiance) and dimensionless for a reflectance.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

// Where a spectrum may be non-zero: [lo, hi] in nm (possibly infinite).
struct SpectralDomain {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool bounded() const { return lo > -std::numeric_limits<double>::infinity() && hi < std::numeric_limits<double>::infinity(); }
};

// The interface every kind of spectrum implements. Implementations are
// immutable once built and safe to evaluate from many threads.
class SpectrumNode {
 public:
  virtual ~SpectrumNode() = default;
  virtual double eval(double nm) const = 0;
  virtual double max_value() const = 0;
  virtual SpectralDomain domain() const { return {}; }
  // Abscissae in [lo, hi] where the function is not smooth or varies fast;
  // quadrature splits there (tabulated grids, a line's core).
  virtual void breakpoints(double lo, double hi, std::vector<double>& out) const;
  virtual std::string describe() const = 0;
};

class Spectrum {
 public:
  Spectrum();  // identically zero
  explicit Spectrum(std::shared_ptr<const SpectrumNode> node);

  double operator()(double nm) const { return node_->eval(nm); }
  SampledSpectrum sample(const SampledWavelengths& lambda) const;
  double max_value() const { return node_->max_value(); }
  SpectralDomain domain() const { return node_->domain(); }
  std::vector<double> breakpoints(double lo, double hi) const;
  std::string describe() const { return node_->describe(); }

  friend Spectrum operator+(const Spectrum& a, const Spectrum& b);
  friend Spectrum operator*(const Spectrum& a, const Spectrum& b);  // product of the functions
  friend Spectrum operator*(const Spectrum& a, double s);
  friend Spectrum operator*(double s, const Spectrum& a) { return a * s; }

 private:
  std::shared_ptr<const SpectrumNode> node_;
};

// The same value at every wavelength (unbounded domain).
Spectrum constant_spectrum(double value);

}  // namespace candela
