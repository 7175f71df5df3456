#include "integrators/renderer.h"

#include <algorithm>
#include <chrono>
#include <tbb/blocked_range2d.h>
#include "parallel/parallel_for.h"
#include <memory>
#include <thread>

#include "integrators/thread_limit.h"

namespace candela {

RenderStats render_image(const Scene& scene, const Camera& camera, const RenderSettingsResolved& settings,
                         Film& film, const RenderControl& control) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  const auto limit = thread_limit(settings.threads);
  const PathTracer tracer(scene, settings.tracer);
  RenderStats stats;
  stats.spp_requested = settings.spp;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> camera_rays{0}, bounce_rays{0}, shadow_rays{0};
  const int w = camera.width(), h = camera.height();
  // Passes of a few samples each: stopping keeps whole passes (and any tiles
  // done of the next). The first pass is one sample per pixel and always runs
  // to the end, so a stopped render still covers every pixel.
  const int begin = settings.first_sample;
  const auto pass_end = [&](int first) { return std::min(settings.spp, first == begin ? first + 1 : first + 4); };
  for (int first = begin; first < settings.spp && !stop; first = pass_end(first)) {
    const int last = pass_end(first);
    const bool cancellable = first > begin;
    candela::parallel_for(tbb::blocked_range2d<int>(0, h, 16, 0, w, 16), [&](const tbb::blocked_range2d<int>& tile) {
      if (cancellable && stop.load(std::memory_order_relaxed)) return;
      RayCounts rays;
      for (int y = tile.rows().begin(); y < tile.rows().end(); ++y) {
        for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
          const std::uint64_t pixel = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(w) + static_cast<std::uint64_t>(x);
          for (int s = first; s < last; ++s) {
            SampleStream stream(settings.seed, pixel, static_cast<std::uint64_t>(s), settings.tracer.sampler);
            // The camera ray first, the wavelengths (not needed before the first hit) after: the ray's chain of
            // dependent operations starts sooner, and the wavelengths' run alongside it (the same values).
            const glm::vec2 film_pos = glm::vec2(static_cast<float>(x), static_cast<float>(y)) + stream.pixel_offset();
            const CameraRay cr = camera.generate_ray(film_pos);
            SampledWavelengths lambda = scene.wavelengths().sample(stream.wavelength_u());
            Ray ray = cr.ray();
            const SampledSpectrum L = tracer.radiance(ray, lambda, stream, rays, control.observer);
            film.add_sample(x, y, L, lambda);
          }
        }
      }
      camera_rays.fetch_add(rays.camera, std::memory_order_relaxed);
      bounce_rays.fetch_add(rays.bounce, std::memory_order_relaxed);
      shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
      if (control.stop_requested(elapsed())) stop = true;
    });
    if (!stop || !cancellable) ++stats.passes_completed;
    if (control.progress) control.progress(static_cast<double>(last - begin) / (settings.spp - begin), elapsed());
  }
  stats.stopped_early = stop.load();
  stats.seconds = elapsed();
  stats.rays = {camera_rays.load(), bounce_rays.load(), shadow_rays.load()};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) stats.paths += film.samples(x, y);
  return stats;
}

}  // namespace candela
