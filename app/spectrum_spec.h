#pragma once
// The command line's spectrum notation: "blackbody:2856", "illuminant:D65",
// "line:555" or "line:555:10" (centre and FWHM, nm; default FWHM 1 nm),
// "constant:1", "file:path.csv" (two columns: nm, value).

#include <optional>
#include <string>

#include "spectral/spectrum.h"

namespace candela {

struct SpectrumSpec {
  Spectrum spectrum;
  std::string kind;                 // "blackbody", "illuminant", "line", "constant", "file"
  std::optional<double> kelvin;     // set for a blackbody
  double domain_lo = 0.0, domain_hi = 0.0;  // the spectrum's own domain, for efficacy and radiance
};

// Throws std::invalid_argument with a one-line message on a bad spec.
SpectrumSpec parse_spectrum_spec(const std::string& text);

}  // namespace candela
