#include "spectral/cie_observer.h"

#include <array>
#include <vector>

#include "spectral/cie_data.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

Spectrum from_table(const cie_data::RegularTable& t) {
  return regular_tabulated_spectrum(t.start_nm, t.step_nm, std::vector<double>(t.values, t.values + t.size));
}

}  // namespace

// Immutable after their thread-safe first initialisation.
const Spectrum& cie_x_bar() {
  static const Spectrum s = from_table(cie_data::cie1931_x());
  return s;
}
const Spectrum& cie_y_bar() {
  static const Spectrum s = from_table(cie_data::cie1931_y());
  return s;
}
const Spectrum& cie_z_bar() {
  static const Spectrum s = from_table(cie_data::cie1931_z());
  return s;
}
const Spectrum& photopic_v() { return cie_y_bar(); }
const Spectrum& scotopic_v() {
  static const Spectrum s = from_table(cie_data::cie1951_scotopic());
  return s;
}

namespace {

// x-bar, y-bar and z-bar interleaved on their common grid, interpolated
// linearly as their tabulated spectra are (zero outside), with one index
// computation for the three. Immutable after initialisation.
class XyzBarTable {
 public:
  XyzBarTable() {
    const cie_data::RegularTable &x = cie_data::cie1931_x(), &y = cie_data::cie1931_y(), &z = cie_data::cie1931_z();
    if (x.size < 2 || y.start_nm != x.start_nm || z.start_nm != x.start_nm || y.step_nm != x.step_nm ||
        z.step_nm != x.step_nm || y.size != x.size || z.size != x.size)
      return;  // no common grid: sample the three spectra
    start_ = x.start_nm, step_ = x.step_nm, inv_step_ = 1.0 / x.step_nm;
    end_ = x.start_nm + static_cast<double>(x.size - 1) * x.step_nm;
    values_.resize(x.size + 1);
    for (std::size_t i = 0; i < x.size; ++i) values_[i] = {x.values[i], y.values[i], z.values[i]};
    values_[x.size] = values_[x.size - 1];  // so that the lookup at the last node needs no clamp
  }

  SampledXyzBar sample(const SampledWavelengths& lambda) const {
    if (values_.empty())
      return {cie_x_bar().sample(lambda), cie_y_bar().sample(lambda), cie_z_bar().sample(lambda)};
    SampledXyzBar bar;
    for (int k = 0; k < SampledSpectrum::kSize; ++k) {
      const double nm = lambda[k];
      if (!(nm >= start_ && nm <= end_)) {
        bar.x[k] = bar.y[k] = bar.z[k] = 0.0f;
        continue;
      }
      const double u = (nm - start_) * inv_step_;
      const auto i = static_cast<std::size_t>(u);
      const double t = (nm - (start_ + static_cast<double>(i) * step_)) * inv_step_;
      const auto& a = values_[i];
      const auto& b = values_[i + 1];
      bar.x[k] = static_cast<float>(a[0] + t * (b[0] - a[0]));
      bar.y[k] = static_cast<float>(a[1] + t * (b[1] - a[1]));
      bar.z[k] = static_cast<float>(a[2] + t * (b[2] - a[2]));
    }
    return bar;
  }

 private:
  double start_ = 0.0, end_ = 0.0, step_ = 1.0, inv_step_ = 1.0;
  std::vector<std::array<double, 3>> values_;
};

}  // namespace

SampledXyzBar sample_xyz_bar(const SampledWavelengths& lambda) {
  static const XyzBarTable table;
  return table.sample(lambda);
}

}  // namespace candela
