#pragma once
// Renders a camera image with the path tracer in parallel over tiles (TBB).
// Samples are added in passes over the whole image, so a render stopped early
// (Ctrl-C, a time limit) is a complete image with fewer samples per pixel. The
// result depends only on the seed, never on the thread count.

#include <atomic>
#include <cstdint>
#include <functional>

#include "integrators/camera.h"
#include "integrators/film.h"
#include "integrators/path_tracer.h"
#include "scenes/scene.h"

namespace candela {

struct RenderControl {
  const std::atomic<bool>* cancel = nullptr;  // set from a signal handler to stop
  double time_limit_s = 0.0;                  // 0: no limit
  // Called from the calling thread with the fraction done (0..1) and seconds elapsed.
  std::function<void(double, double)> progress;
  // Instrumentation: shown every ray cast, from the rendering threads (see RayObserver).
  RayObserver* observer = nullptr;

  // Cancelled, or past the time limit after elapsed_s seconds.
  bool stop_requested(double elapsed_s) const {
    return (cancel && cancel->load()) || (time_limit_s > 0.0 && elapsed_s > time_limit_s);
  }
};

struct RenderStats {
  int spp_requested = 0;
  int passes_completed = 0;
  double seconds = 0.0;
  bool stopped_early = false;
  std::uint64_t paths = 0;
  RayCounts rays;  // cast by the paths of the passes (and tiles) rendered
};

struct RenderSettingsResolved {
  int spp = 64;
  // Samples (passes) [first_sample, spp) are rendered: 0 for a whole run, a part's first index for a share of a
  // split run (sample_range.h).
  int first_sample = 0;
  PathTracerSettings tracer;
  std::uint64_t seed = 0;
  int threads = 0;  // 0: all cores
};

RenderStats render_image(const Scene& scene, const Camera& camera, const RenderSettingsResolved& settings,
                         Film& film, const RenderControl& control);

}  // namespace candela
