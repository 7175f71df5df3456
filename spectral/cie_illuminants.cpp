#include "spectral/cie_illuminants.h"

#include "spectral/cie_data.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {

std::optional<Spectrum> cie_illuminant(std::string_view name) {
  // E is defined as equal energy at every wavelength: no table needed.
  if (name == "E") return constant_spectrum(1.0);
  for (const auto& entry : cie_data::illuminants()) {
    if (name == entry.name) {
      const auto& t = entry.table;
      return regular_tabulated_spectrum(t.start_nm, t.step_nm, std::vector<double>(t.values, t.values + t.size));
    }
  }
  return std::nullopt;
}

std::vector<std::string> cie_illuminant_names() {
  std::vector<std::string> names{"E"};
  for (const auto& entry : cie_data::illuminants()) names.emplace_back(entry.name);
  return names;
}

}  // namespace candela
