#include "integrators/illuminance_image.h"

#include <tbb/blocked_range.h>
#include "parallel/parallel_for.h"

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
                                          const IlluminanceImageSettings& settings) {
  if (settings.samples < 1) throw std::invalid_argument("illuminance image: expected at least 1 sample per pixel");
  const int w = camera.width(), h = camera.height();
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  IlluminanceImage out;
  out.width = w, out.height = h;
  out.lux.assign(pixels, NAN);
  out.standard_error.assign(pixels, NAN);
  out.non_finite.assign(pixels, 0);
  const ProbeEstimator estimator(scene, settings.tracer);
  const std::uint64_t seed = mix64(settings.seed ^ kIlluminanceStreamKey);
  const auto limit = thread_limit(settings.threads);
  candela::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
        const CameraRay cr = camera.generate_ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
        RunningStatistics stats;
        for (int s = 0; s < settings.samples; ++s) {
          SampleStream stream(seed, pixel, static_cast<std::uint64_t>(s));
          SampledWavelengths lambda = scene.wavelengths().sample(stream.wavelength_u());
          Ray ray;
          ray.origin = cr.origin;
          ray.direction = cr.direction;
          const auto point = first_diffuse_hit(scene, ray, settings.max_specular_bounces, stream, lambda);
          if (!point) continue;  // this sample's path reached no surface point: not an estimate of one
          const double e = estimator.illuminance(point->position, point->normal, stream).photopic;
          if (!std::isfinite(e)) ++out.non_finite[pixel];
          stats.add(std::isfinite(e) ? e : 0.0);
        }
        if (stats.count() == 0) continue;
        const double n = static_cast<double>(stats.count());
        out.lux[pixel] = stats.mean();
        out.standard_error[pixel] = stats.count() > 1 ? std::sqrt(stats.m2() / (n - 1.0) / n) : NAN;
      }
  });
  return out;
}

}  // namespace candela
