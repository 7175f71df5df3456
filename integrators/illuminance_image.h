#pragma once
// The illuminance reaching the surface seen through each pixel: for the
// false-colour view of a rendered image in lux. The camera ray through the
// pixel's centre is followed through specular surfaces (mirrors, glass: a
// lobe chosen by the BSDF's own sampling) to its first non-specular hit; at
// that point the probes' illuminance estimator (ProbeEstimator::illuminance:
// next-event estimation to every light plus a cosine-weighted hemisphere ray
// for indirect light, MIS-combined) estimates E = integral of L cos theta over
// the hemisphere on the side the camera sees, in lx (photopic, K_m V). Computed
// only when asked for: render_image does none of this.
//
// A pixel's value is the mean over its samples that reached a surface point
// (behind glass, samples choose reflection or refraction and may see
// different points). A pixel none of whose samples reached one (the ray leaves
// the scene, meets a shape without a material, an emitter, or stays on
// specular surfaces for max_specular_bounces) has no value: NaN, never 0.

#include <cstdint>
#include <vector>

#include "integrators/camera.h"
#include "integrators/path_tracer.h"
#include "integrators/renderer.h"
#include "scenes/scene.h"

namespace candela {

struct IlluminanceImageSettings {
  int samples = 64;  // per pixel
  std::uint64_t seed = 0;
  int threads = 0;   // 0: all cores
  // Indirect light as the probes trace it (Russian roulette below throughput 0.1, see probe_runner.h).
  PathTracerSettings tracer{.roulette_threshold = 0.1f};
  int max_specular_bounces = 8;
};

struct IlluminanceImage {
  int width = 0, height = 0;
  std::vector<double> lux;             // per pixel, row-major, row 0 at the top; NaN: no visible surface point
  std::vector<double> standard_error;  // of each pixel's mean, lx (NaN where lux is, or from fewer than 2 samples)
  std::vector<std::uint64_t> non_finite;  // samples per pixel that were not finite: counted, added as 0
  int samples_per_pixel = 0;  // traced for every pixel: settings.samples, or fewer when stopped early
  bool stopped_early = false;

  double at(int x, int y) const { return lux[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x]; }
  double error_at(int x, int y) const {
    return standard_error[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x];
  }
};

// Deterministic for a seed, whatever the thread count. Throws std::invalid_argument unless settings.samples >= 1.
// Samples are taken in rounds over all pixels (1, 1, 2, 4, 8, then 8 at a time per pixel); after each, control.progress gets the
// fraction done, and a cancel or time limit of control stops the run there (never before the first round), with
// stopped_early set and the samples of the rounds done in every pixel. A stopped run's pixels are exactly those of
// a whole run with that many samples.
IlluminanceImage render_illuminance_image(const Scene& scene, const Camera& camera,
                                          const IlluminanceImageSettings& settings, const RenderControl& control = {});

}  // namespace candela
