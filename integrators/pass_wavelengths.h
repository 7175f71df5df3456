#pragma once
// The hero wavelengths of a pass of a pass-based integrator (photon mapping):
// one set shared by every photon and camera or probe path of the pass, the
// hero stratified over the passes (the R1 sequence from a seed-dependent start)
// in the primary sample space of the scene's distribution (Scene::wavelengths).

#include <cmath>
#include <cstdint>

#include "integrators/sample_stream.h"
#include "spectral/wavelength_distribution.h"

namespace candela {

inline SampledWavelengths pass_wavelengths(const WavelengthDistribution& distribution, std::uint64_t seed,
                                           std::uint64_t pass) {
  const double start = static_cast<double>(mix64(seed ^ 0x7761766573ULL) >> 11) * 0x1.0p-53;
  double u = start + static_cast<double>(pass) * 0.6180339887498949;
  u -= std::floor(u);
  return distribution.sample(u);
}

}  // namespace candela
