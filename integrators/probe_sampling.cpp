#include "integrators/probe_sampling.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "geometry/frame.h"
#include "geometry/ray_offset.h"

namespace candela {

Ray probe_cone_ray(const glm::vec3& p, const glm::vec3& axis, float aperture, float position_error, const glm::vec2& u) {
  const float cos_max = std::cos(aperture);
  const float z = 1.0f - u.x * (1.0f - cos_max);
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * std::numbers::pi_v<float> * u.y;
  Ray ray;
  ray.direction = glm::normalize(Frame::from_normal(axis).to_world({r * std::cos(phi), r * std::sin(phi), z}));
  ray.origin = offset_ray_origin(p, axis, position_error, axis);
  return ray;
}

SampledSpectrum probe_direct_irradiance(const Scene& scene, const glm::vec3& p, const glm::vec3& n,
                                        float position_error, const SampledWavelengths& lambda, SampleStream& stream) {
  SampledSpectrum e(0.0f);
  const LightSampleContext ctx{p, n};
  for (const Light* light : scene.lights()) {
    const auto ls = light->sample_li(ctx, stream.next_2d(), lambda);
    if (!ls || !(ls->pdf > 0.0f)) continue;
    const float c = glm::dot(ls->wi, n);
    if (c <= 0.0f) continue;
    Ray shadow;
    shadow.origin = offset_ray_origin(p, n, position_error, ls->wi);
    shadow.direction = ls->wi;
    shadow.tmax = std::isinf(ls->distance) ? INFINITY : glm::length(ls->p_light - shadow.origin) * (1.0f - kShadowEpsilon);
    if (scene.geometry().occluded(shadow)) continue;
    e += ls->radiance * (c / ls->pdf);
  }
  return e;
}

}  // namespace candela
