#pragma once
// A deliberately minimal path tracer over a bench scene's own Embree scene, to measure what share of a path
// tracer's CPU time Embree takes when almost nothing is done around it (README, "Time outside Embree"). It is not
// a renderer: one grey albedo per shape (its Lambert's reflectance at 550 nm; other materials black), the scene's
// one rectangular emitter sampled by area with the radiance it has at 550 nm, no MIS (emitters seen after the
// camera ray are left to next-event estimation), float throughout, a fixed 1e-4 m ray offset instead of error
// bounds, PCG32 values instead of a stratified sampler, no spectra and no film: each path adds to one sum.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "bench/bench_support.h"

namespace candela::bench {

struct MinimalRun {
  double sum = 0.0;  // of every path's radiance, W m^-2 sr^-1 nm^-1 at 550 nm
  RayCounts rays;
};

class MinimalPathTracer {
 public:
  // Throws std::invalid_argument unless the scene has exactly one emitter and it is a rectangle.
  explicit MinimalPathTracer(const CornellBox& box);

  // One path per pixel of box's camera, max_depth scattering vertices, roulette as the path tracer's images
  // (from the third vertex, survival max(beta, 1)), on the calling thread. record, when given, receives every ray
  // as cast (for a replay through bench::replay).
  MinimalRun render(int max_depth, std::uint64_t seed, std::vector<RecordedRay>* record = nullptr) const;

 private:
  const CornellBox& box_;
  std::vector<float> albedo_;  // per Embree geometry (shape index)
  std::uint32_t emitter_ = 0;
  glm::vec3 corner_{0.0f}, edge1_{0.0f}, edge2_{0.0f}, light_normal_{0.0f};
  float area_ = 0.0f, radiance_ = 0.0f;
};

}  // namespace candela::bench
