#pragma once
// Stochastic progressive photon mapping (Hachisuka & Jensen 2009) in the
// memoryless form of Knaus & Zwicker 2011, spectral.
//
// Every pass, at its own set of hero wavelengths (stratified over passes):
//  1. camera paths (or probe rays) follow specular events to their first
//     non-specular point, a visible point, adding emission seen directly or
//     through specular surfaces and next-event estimation there (direct light);
//     an illuminance probe on a surface is its own visible point;
//  2. the visible points go into a hash grid (integrators/visible_point_grid.h),
//     each with the pass's radius r_i (r_i^2 = r_1^2 t_i, progressive_radius.h);
//  3. photons are traced from the lights (power-proportional) and every one that
//     arrives at a non-specular surface after at least one scattering event (all
//     light but the direct) is added to the visible points within their radius,
//     weighted by the BSDF: L = sum f Phi / (pi r^2) (irradiance probes: E = sum Phi / (pi r^2));
//  4. each pixel or probe point gets that pass's estimate, independent of the
//     other passes'; nothing of a pass is kept but the film's or the probe's sums,
//     so memory does not grow with the passes.
// The mean over passes converges (bias ~ mean r_i^2, variance ~ 1 / (N^2 sum 1/r_i^2));
// its standard error is the spread of the passes; probes also report a bias
// estimate (progressive_bias.h). Images: stderr.Y is the noise only.

#include <cstddef>
#include <mutex>

#include "integrators/integrator.h"
#include "integrators/sppm_settings.h"

namespace candela {

// What one image pass holds (the largest pass of the latest render): the visible points, the per-pixel arrays and
// the grid. The film is the caller's and not counted.
struct SppmPassMemory {
  std::size_t visible_points = 0;
  std::size_t bytes_per_visible_point = 0;  // sizeof the stored point
  std::size_t visible_point_bytes = 0;      // the points' array (capacity) and the grid's build inputs
  std::size_t per_pixel_bytes = 0;          // every per-pixel array of the pass (capacity)
  std::size_t grid_bytes = 0;               // VisiblePointGrid::bytes()
  std::size_t total() const { return visible_point_bytes + per_pixel_bytes + grid_bytes; }
};

class SppmIntegrator final : public Integrator {
 public:
  SppmIntegrator(const Scene& scene, SppmSettings settings);

  std::string name() const override { return "sppm"; }
  std::string summary() const override;
  std::vector<IntegratorParameter> parameters() const override;
  std::string error_meaning() const override;
  RenderStats render(const Camera& camera, const RenderSettingsResolved& settings, Film& film,
                     const RenderControl& control) const override;
  ProbeRun measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const override;

  // The memory an image pass holds per pixel (its sample, its visible point slot and the grid's share of about
  // 28 B), for the memory check before a render; the photons of a pass are splatted block by block, not stored.
  static std::size_t image_bytes_per_pixel();

  float probe_initial_radius() const { return probe_radius_; }
  // The latest render's pass working set (for benchmarks).
  SppmPassMemory last_pass_memory() const {
    std::lock_guard lock(memory_mutex_);
    return memory_;
  }

 private:
  const Scene& scene_;
  SppmSettings settings_;
  float probe_radius_;
  mutable std::mutex memory_mutex_;
  mutable SppmPassMemory memory_;
};

}  // namespace candela
