#include "spectral/tabulated_spectrum.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace candela {
namespace {

class TabulatedNode final : public SpectrumNode {
 public:
  TabulatedNode(std::vector<double> nm, std::vector<double> v, Extrapolation e)
      : nm_(std::move(nm)), v_(std::move(v)), extrapolation_(e) {
    max_ = *std::max_element(v_.begin(), v_.end());
  }

  double eval(double x) const override {
    if (x <= nm_.front()) return x == nm_.front() || extrapolation_ == Extrapolation::clamp ? v_.front() : 0.0;
    if (x >= nm_.back()) return x == nm_.back() || extrapolation_ == Extrapolation::clamp ? v_.back() : 0.0;
    const auto it = std::upper_bound(nm_.begin(), nm_.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - nm_.begin()) - 1;
    const double t = (x - nm_[i]) / (nm_[i + 1] - nm_[i]);
    return v_[i] + t * (v_[i + 1] - v_[i]);
  }
  double max_value() const override { return max_; }
  SpectralDomain domain() const override {
    if (extrapolation_ == Extrapolation::clamp) return {};
    return {nm_.front(), nm_.back()};
  }
  void breakpoints(double lo, double hi, std::vector<double>& out) const override {
    for (double x : nm_)
      if (x >= lo && x <= hi) out.push_back(x);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << "tabulated, " << nm_.size() << " samples over " << nm_.front() << "-" << nm_.back() << " nm";
    return s.str();
  }

 private:
  std::vector<double> nm_, v_;
  Extrapolation extrapolation_;
  double max_ = 0.0;
};

}  // namespace

Spectrum tabulated_spectrum(std::vector<double> nm, std::vector<double> values, Extrapolation extrapolation,
                            bool non_negative) {
  if (nm.size() != values.size()) {
    std::ostringstream s;
    s << "tabulated spectrum: " << nm.size() << " wavelengths but " << values.size() << " values";
    throw std::invalid_argument(s.str());
  }
  if (nm.size() < 2) throw std::invalid_argument("tabulated spectrum: at least 2 samples are needed");
  for (std::size_t i = 0; i < nm.size(); ++i) {
    std::ostringstream s;
    if (!std::isfinite(nm[i]) || nm[i] <= 0.0) {
      s << "tabulated spectrum: wavelength #" << i << " is " << nm[i] << ", expected a finite value > 0 nm";
      throw std::invalid_argument(s.str());
    }
    if (!std::isfinite(values[i]) || (non_negative && values[i] < 0.0)) {
      s << "tabulated spectrum: value #" << i << " (at " << nm[i] << " nm) is " << values[i]
        << ", expected a finite value" << (non_negative ? " >= 0" : "");
      throw std::invalid_argument(s.str());
    }
    if (i > 0 && !(nm[i] > nm[i - 1])) {
      s << "tabulated spectrum: wavelengths must increase strictly, but #" << i << " (" << nm[i]
        << " nm) follows " << nm[i - 1] << " nm";
      throw std::invalid_argument(s.str());
    }
  }
  return Spectrum(std::make_shared<TabulatedNode>(std::move(nm), std::move(values), extrapolation));
}

Spectrum regular_tabulated_spectrum(double start_nm, double step_nm, std::vector<double> values,
                                    Extrapolation extrapolation) {
  std::vector<double> nm(values.size());
  for (std::size_t i = 0; i < nm.size(); ++i) nm[i] = start_nm + static_cast<double>(i) * step_nm;
  return tabulated_spectrum(std::move(nm), std::move(values), extrapolation);
}

}  // namespace candela
