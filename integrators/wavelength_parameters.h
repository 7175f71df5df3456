#pragma once
// The wavelength distribution an integrator draws from, as reported with its
// parameters (EXR candela.integrator.wavelengths*, the JSON run record's
// run.integrator.parameters, `candela info`).

#include <sstream>
#include <vector>

#include "integrators/integrator.h"
#include "spectral/wavelength_distribution.h"

namespace candela {

inline void add_wavelength_parameters(const WavelengthDistribution& d, std::vector<IntegratorParameter>& out) {
  std::string name = to_string(d.strategy());
  if (d.requested() != d.strategy()) name += " (" + to_string(d.requested()) + " asked for; `candela info` says why)";
  out.push_back({"wavelengths", name});
  if (d.strategy() == WavelengthStrategy::adaptive) {
    std::ostringstream share;
    share << d.visible_share();
    out.push_back({"wavelengths_visible_share", share.str()});
    out.push_back({"wavelengths_bins", std::to_string(d.bins())});
  }
}

}  // namespace candela
