#pragma once
// The CIE standard illuminants (relative spectral power, shape only): A, B, C,
// D50, D55, D65, D93, F1-F12 as tabulated by colord-data (zero outside their
// tables), and E, equal energy at every wavelength.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/spectrum.h"

namespace candela {

// By name ("A", "D65", "F11"...; case-sensitive), or nullopt if unknown.
std::optional<Spectrum> cie_illuminant(std::string_view name);
std::vector<std::string> cie_illuminant_names();

}  // namespace candela
