#pragma once
// Measured complex indices of refraction (eta + i k) of metals, by name.
//
//   "Au" (gold), "Ag" (silver), "Cu" (copper): P. B. Johnson and R. W. Christy,
//       "Optical constants of the noble metals", Phys. Rev. B 6, 4370-4379 (1972),
//       room temperature, 187.9-1937 nm.
//   "Al" (aluminium, also "aluminum"): A. D. Rakic, "Algorithm for the
//       determination of intrinsic optical constants of metal films: application
//       to aluminum", Appl. Opt. 34, 4755-4767 (1995), 206.6-1239.9 nm here.
//
// The tables (metal_data.cpp) are the rows of the refractiveindex.info
// database files, copied verbatim (see there for the files). Between rows the
// spectra interpolate linearly in wavelength; outside, the end values continue
// (never reached over the transported range, which the tables cover).

#include <optional>
#include <string_view>

#include "materials/index_of_refraction.h"

namespace candela {

// {eta, k} of a named metal relative to vacuum (air), or nullopt for an unknown
// name. Accepts the chemical symbols above and "gold", "silver", "copper",
// "aluminium", "aluminum".
std::optional<ComplexIor> metal_ior(std::string_view name);

}  // namespace candela
