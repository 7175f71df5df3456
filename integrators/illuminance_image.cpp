#include "integrators/illuminance_image.h"

#include <tbb/blocked_range.h>
#include "parallel/parallel_for.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>
#include <stdexcept>

#include "geometry/ray_offset.h"
#include "integrators/next_event.h"
#include "integrators/probe_estimator.h"
#include "integrators/running_statistics.h"
#include "integrators/thread_limit.h"

namespace candela {
namespace {

// Keeps the per-pixel streams apart from the render's own (which uses the seed as given).
constexpr std::uint64_t kIlluminanceStreamKey = 0x696c6c756d696e61ULL;  // "illumina"

struct VisiblePoint {
  glm::vec3 position;
  glm::vec3 normal;  // the geometric normal, on the side the camera ray arrives from
};

// The first non-specular surface point along the ray, following specular surfaces.
std::optional<VisiblePoint> first_diffuse_hit(const Scene& scene, Ray ray, int max_specular, SampleStream& stream,
                                              SampledWavelengths& lambda) {
  for (int bounce = 0; bounce <= max_specular; ++bounce) {
    const auto hit = scene.geometry().intersect(ray);
    if (!hit) return std::nullopt;
    const ShapeBinding& binding = scene.binding(hit->shape_index);
    if (!binding.bsdf) return std::nullopt;
    if (!binding.bsdf->is_specular()) {
      const glm::vec3 n = glm::dot(hit->geometric_normal, ray.direction) < 0.0f ? hit->geometric_normal
                                                                                 : -hit->geometric_normal;
      return VisiblePoint{hit->position, n};
    }
    const Frame frame = shading_frame(*hit);
    const auto bs = binding.bsdf->sample(frame.to_local(-ray.direction), stream.next_1d(), stream.next_2d(), lambda);
    if (!bs || !(bs->pdf > 0.0f)) return std::nullopt;
    ray = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));
  }
  return std::nullopt;
}

}  // namespace

IlluminanceImage render_illuminance_image(const Scene& scene, const Camera& camera,
                                          const IlluminanceImageSettings& settings, const RenderControl& control) {
  if (settings.samples < 1) throw std::invalid_argument("illuminance image: expected at least 1 sample per pixel");
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const int w = camera.width(), h = camera.height();
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  IlluminanceImage out;
  out.width = w, out.height = h;
  out.lux.assign(pixels, NAN);
  out.standard_error.assign(pixels, NAN);
  out.non_finite.assign(pixels, 0);
  std::vector<RunningStatistics> stats(pixels);
  const ProbeEstimator estimator(scene, settings.tracer);
  const std::uint64_t seed = mix64(settings.seed ^ kIlluminanceStreamKey);
  const auto limit = thread_limit(settings.threads);
  // Rounds of samples [done, next) for every pixel, doubling up to 8 (1, 1, 2, 4, 8, 8, ...): a stop is honoured
  // between rounds, after the first, so it waits for at most 8 samples per pixel. Each pixel adds its samples in
  // index order whatever the rounds, so a whole run gives the same bits as one round would.
  int done = 0;
  while (done < settings.samples) {
    if (done > 0 && control.stop_requested(elapsed())) {
      out.stopped_early = true;
      break;
    }
    const int next = std::min(settings.samples, done + std::clamp(done, 1, 8));
    candela::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
      for (int y = rows.begin(); y < rows.end(); ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
          const CameraRay cr = camera.generate_ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
          for (int s = done; s < next; ++s) {
            SampleStream stream(seed, pixel, static_cast<std::uint64_t>(s));
            SampledWavelengths lambda = scene.wavelengths().sample(stream.wavelength_u());
            Ray ray = cr.ray();
            const auto point = first_diffuse_hit(scene, ray, settings.max_specular_bounces, stream, lambda);
            if (!point) continue;  // this sample's path reached no surface point: not an estimate of one
            const double e = estimator.illuminance(point->position, point->normal, stream).photopic;
            if (!std::isfinite(e)) ++out.non_finite[pixel];
            stats[pixel].add(std::isfinite(e) ? e : 0.0);
          }
        }
    });
    done = next;
    if (control.progress) control.progress(static_cast<double>(done) / settings.samples, elapsed());
  }
  out.samples_per_pixel = done;
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    const RunningStatistics& st = stats[pixel];
    if (st.count() == 0) continue;
    const double n = static_cast<double>(st.count());
    out.lux[pixel] = st.mean();
    out.standard_error[pixel] = st.count() > 1 ? std::sqrt(st.m2() / (n - 1.0) / n) : NAN;
  }
  return out;
}

}  // namespace candela
