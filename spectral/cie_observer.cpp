#include "spectral/cie_observer.h"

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

SampledXyzBar sample_xyz_bar(const SampledWavelengths& lambda) {
  return {cie_x_bar().sample(lambda), cie_y_bar().sample(lambda), cie_z_bar().sample(lambda)};
}

}  // namespace candela
