#pragma once
// Correlated colour temperature: the temperature of the Planckian radiator
// whose chromaticity is nearest in the CIE 1960 (u, v) diagram (CIE 15:2004).
// Computed by direct minimisation against the Planckian locus integrated with
// the same CMFs as everything else (no isotemperature-line table), which is
// accurate to well below 0.1 K; Robertson's method is an approximation of it.

#include "spectral/colorimetry.h"

namespace candela {

struct CctResult {
  double kelvin = 0.0;  // correlated colour temperature
  double duv = 0.0;     // signed distance from the locus in (u, v); > 0 above (greenish)
  bool valid = false;   // false beyond |Duv| = 0.05 or at the ends of [500 K, 1e6 K]
};

// The CIE 1960 UCS coordinates of a chromaticity.
struct Uv {
  double u = 0.0, v = 0.0;
};
Uv cie1960_uv(const Chromaticity& xy);

// Chromaticity of a black body at kelvin (> 0).
Chromaticity planckian_chromaticity(double kelvin);

CctResult correlated_colour_temperature(const Chromaticity& xy);

}  // namespace candela
