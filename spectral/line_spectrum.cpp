#include "spectral/line_spectrum.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace candela {
namespace {

class LineNode final : public SpectrumNode {
 public:
  LineNode(double centre, double fwhm)
      : centre_(centre), fwhm_(fwhm), sigma_(fwhm / (2.0 * std::sqrt(2.0 * std::numbers::ln2))) {
    peak_ = 1.0 / (sigma_ * std::sqrt(2.0 * std::numbers::pi));
  }
  double eval(double nm) const override {
    const double t = (nm - centre_) / sigma_;
    if (std::abs(t) > 40.0) return 0.0;
    return peak_ * std::exp(-0.5 * t * t);
  }
  double max_value() const override { return peak_; }
  SpectralDomain domain() const override { return {centre_ - 40.0 * sigma_, centre_ + 40.0 * sigma_}; }
  void breakpoints(double lo, double hi, std::vector<double>& out) const override {
    // Enough nodes across the core (+-8 sigma, steps of sigma/4) for
    // Gauss-Legendre quadrature to resolve the line whatever its width.
    for (int k = -32; k <= 32; ++k) {
      const double x = centre_ + 0.25 * k * sigma_;
      if (x >= lo && x <= hi) out.push_back(x);
    }
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "line at " << centre_ << " nm, FWHM " << fwhm_ << " nm";
    return s.str();
  }

 private:
  double centre_, fwhm_, sigma_, peak_;
};

}  // namespace

Spectrum line_spectrum(double centre_nm, double fwhm_nm) {
  if (!std::isfinite(centre_nm) || centre_nm <= 0.0) {
    std::ostringstream s;
    s << "line centre is " << centre_nm << " nm, expected a finite wavelength > 0";
    throw std::invalid_argument(s.str());
  }
  if (!std::isfinite(fwhm_nm) || fwhm_nm <= 0.0) {
    std::ostringstream s;
    s << "line FWHM is " << fwhm_nm << " nm, expected a finite width > 0";
    throw std::invalid_argument(s.str());
  }
  return Spectrum(std::make_shared<LineNode>(centre_nm, fwhm_nm));
}

}  // namespace candela
