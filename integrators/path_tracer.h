#pragma once
// The unidirectional path tracer of the course's final algorithm: next-event
// estimation with a light chosen by the scene's light sampler, BSDF sampling,
// both combined with multiple importance sampling (power heuristic), Russian
// roulette from the path throughput after a few bounces, and a maximum number
// of scattering events (1 = direct lighting only).

#include "geometry/ray.h"
#include "integrators/sample_stream.h"
#include "scenes/scene.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

struct PathTracerSettings {
  int max_depth = 16;
  int roulette_depth = 3;  // scattering events before Russian roulette may end a path
};

class PathTracer {
 public:
  PathTracer(const Scene& scene, PathTracerSettings settings) : scene_(scene), settings_(settings) {}

  // Radiance arriving at ray.origin from -ray.direction, W m^-2 sr^-1 nm^-1.
  SampledSpectrum radiance(Ray ray, SampledWavelengths& lambda, SampleStream& stream) const;

 private:
  const Scene& scene_;
  PathTracerSettings settings_;
};

// Power heuristic with exponent 2 (Veach 1997) for two strategies.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.0f ? a / (a + b) : 0.0f;
}

}  // namespace candela
