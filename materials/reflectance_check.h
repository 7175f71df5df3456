#pragma once
// Load-time validation of a reflectance spectrum: finite and within [0, 1]
// over the transported range (checked at 1 nm).

#include <string>

#include "spectral/spectrum.h"

namespace candela {

// Throws std::invalid_argument naming what (e.g. "lambert reflectance") and the offending wavelength.
void check_reflectance(const Spectrum& s, const std::string& what);

}  // namespace candela
