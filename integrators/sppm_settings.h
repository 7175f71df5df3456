#pragma once
// The parameters of progressive photon mapping (integrators/sppm_integrator.h).

#include <cstdint>

namespace candela {

struct SppmSettings {
  double alpha = 2.0 / 3.0;         // radius reduction: r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1)
  std::uint64_t photons = 0;        // emitted per pass; 0: the image's pixel count (images), 100000 (probes)
  // The first pass's radius. Images: initial_radius_pixels pixel footprints at each visible point (its distance
  // along the camera path times the angle a pixel subtends); probes: initial_radius_m, or (0) 2 % of the scene's
  // bounding-sphere radius.
  float initial_radius_pixels = 2.0f;
  float initial_radius_m = 0.0f;
  int probe_samples = 64;  // visible points per probe point and pass (next-event and cone or hemisphere rays)
  int max_depth = 16;
};

}  // namespace candela
