#include "app/spectrum_spec.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "spectral/blackbody.h"
#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/line_spectrum.h"
#include "spectral/spectrum_csv.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

double parse_number(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw std::invalid_argument(what + " '" + s + "' is not a finite number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

}  // namespace

SpectrumSpec parse_spectrum_spec(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("spectrum '" + text +
                                "' is not of the form kind:value (blackbody:K, illuminant:NAME, line:NM[:FWHM], "
                                "constant:V, file:PATH)");
  SpectrumSpec spec;
  spec.kind = text.substr(0, colon);
  const std::string arg = text.substr(colon + 1);
  if (spec.kind == "blackbody") {
    const double k = parse_number(arg, "temperature");
    if (k <= 0.0) throw std::invalid_argument("blackbody temperature must be > 0 K, got " + arg);
    spec.spectrum = blackbody_spectrum(k);
    spec.kelvin = k;
    spec.domain_lo = 0.0, spec.domain_hi = INFINITY;
  } else if (spec.kind == "illuminant") {
    auto s = cie_illuminant(arg);
    if (!s) {
      std::string names;
      for (const auto& n : cie_illuminant_names()) names += (names.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown CIE illuminant '" + arg + "' (known: " + names + ")");
    }
    spec.spectrum = *s;
  } else if (spec.kind == "line") {
    const auto parts = split(arg, ':');
    if (parts.empty() || parts.size() > 2) throw std::invalid_argument("line spectrum: expected line:NM or line:NM:FWHM");
    const double centre = parse_number(parts[0], "line centre");
    const double fwhm = parts.size() == 2 ? parse_number(parts[1], "line FWHM") : 1.0;
    spec.spectrum = line_spectrum(centre, fwhm);
  } else if (spec.kind == "constant") {
    const double v = parse_number(arg, "constant");
    if (v < 0.0) throw std::invalid_argument("constant spectrum must be >= 0, got " + arg);
    spec.spectrum = constant_spectrum(v);
  } else if (spec.kind == "file") {
    if (arg.empty()) throw std::invalid_argument("file: needs a path");
    spec.spectrum = read_spectrum_csv(arg);
  } else {
    throw std::invalid_argument("unknown spectrum kind '" + spec.kind +
                                "' (expected blackbody, illuminant, line, constant or file)");
  }
  if (!spec.kelvin) {
    // A bounded spectrum's own domain; an unbounded one (a constant) is taken
    // over the range the renderer transports, as documented in --help.
    const SpectralDomain d = spec.spectrum.domain();
    spec.domain_lo = d.bounded() ? d.lo : kCieMinNm;
    spec.domain_hi = d.bounded() ? d.hi : kCieMaxNm;
  }
  return spec;
}

}  // namespace candela
