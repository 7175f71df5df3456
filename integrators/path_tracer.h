#pragma once
// The unidirectional path tracer of the course's final algorithm: next-event
// estimation with a light chosen by the scene's light sampler, BSDF sampling,
// both combined with multiple importance sampling (power heuristic), Russian
// roulette from the path throughput after a few bounces, and a maximum number
// of scattering events (1 = direct lighting only).

#include <cstdint>
#include <vector>

#include "geometry/ray.h"
#include "integrators/next_event.h"
#include "integrators/ray_counts.h"
#include "integrators/sample_stream.h"
#include "integrators/sampler_kind.h"
#include "scenes/scene.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

struct PathTracerSettings {
  int max_depth = 16;
  int roulette_depth = 3;  // scattering events before Russian roulette may end a path
  // Russian roulette as a weight window: a path whose throughput (largest
  // component, without the 1 / eta'^2 radiance scaling of the refractions
  // along it: otherwise a path into glass of index n would be ended with
  // probability 1 - 1 / n^2 and the survivors carry n^2 out, a heavy-tailed
  // estimate) m falls below this threshold survives with probability
  // m / threshold and is reweighted to carry the threshold; at or above it the
  // path goes on (to max_depth). 1 is pbrt-v4's rule; smaller values trade
  // longer paths for less roulette noise (lighting tools such as Radiance stop
  // rays by a minimum weight in the same spirit).
  float roulette_threshold = 1.0f;
  // The sample values of a camera image's paths (sampler_kind.h); the renderer builds each path's SampleStream
  // with it. Probe estimates and the photon integrators number their own samples with the independent sampler.
  SamplerKind sampler = SamplerKind::owen_sobol;
};

class PathTracer {
 public:
  PathTracer(const Scene& scene, PathTracerSettings settings);

  // Radiance arriving at ray.origin from -ray.direction, W m^-2 sr^-1 nm^-1.
  SampledSpectrum radiance(Ray ray, SampledWavelengths& lambda, SampleStream& stream) const;
  // The same, adding the rays cast to counts (and showing each to observer when not null).
  SampledSpectrum radiance(Ray ray, SampledWavelengths& lambda, SampleStream& stream, RayCounts& counts,
                           RayObserver* observer = nullptr) const;

 private:
  const Scene& scene_;
  PathTracerSettings settings_;
  // For MIS: the probability that next-event estimation at the previous vertex (ctx) picked the emitter of this
  // shape, or the i-th light at infinity (as scene.infinite_lights()); precomputed unless the light sampler is
  // spatial.
  float emitter_choice_probability(std::uint32_t shape, const LightSampleContext& ctx) const;
  float infinite_choice_probability(std::size_t i, const LightSampleContext& ctx) const;

  std::vector<float> emitter_probability_;  // by shape index
  std::vector<float> infinite_probability_;
  std::vector<std::size_t> emitter_light_, infinite_light_;  // their indices in the light sampler
};

}  // namespace candela
