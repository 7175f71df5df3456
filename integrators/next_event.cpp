#include "integrators/next_event.h"

#include <cmath>

#include "geometry/ray_offset.h"

namespace candela {

SampledSpectrum estimate_direct_light(const Scene& scene, const ShadingPoint& point, const SampledWavelengths& lambda,
                                      SampleStream& stream, DirectLightWeighting weighting, RayCounts& counts,
                                      RayObserver* observer, const VisibilityHint* hint) {
  const LightSampler& sampler = scene.light_sampler();
  if (sampler.size() == 0) return SampledSpectrum(0.0f);
  const SurfaceHit& hit = *point.hit;
  const LightSampleContext ctx{hit.position, hit.geometric_normal};
  // With one light the choice does not depend on u: its dimension is skipped, not computed (the same values).
  const auto choice = sampler.size() == 1 ? (stream.skip_1d(), sampler.sample(0.0f))
                      : sampler.spatial() ? sampler.sample(ctx, stream.next_1d())
                                          : sampler.sample(stream.next_1d());
  const glm::vec2 u_light = stream.next_2d();
  if (!choice.light || !(choice.probability > 0.0f)) return SampledSpectrum(0.0f);
  const auto ls = choice.light->sample_li(ctx, u_light, lambda);
  if (!ls || !(ls->pdf > 0.0f)) return SampledSpectrum(0.0f);
  const glm::vec3 wi = point.frame.to_local(ls->wi);
  const SampledSpectrum f = point.bsdf->eval(point.wo, wi, lambda) * abs_cos_theta(wi);
  if (f.is_black()) return SampledSpectrum(0.0f);
  const std::optional<bool> known =
      hint ? hint->visible(hit.position, glm::dot(hit.geometric_normal, point.frame.to_world(point.wo)) >= 0.0f
                                             ? hit.geometric_normal
                                             : -hit.geometric_normal,
                           choice.index)
           : std::nullopt;
  if (known) {
    ++counts.shadow_skipped;
    if (!*known) return SampledSpectrum(0.0f);
  } else {
    const Ray shadow = std::isinf(ls->distance) ? spawn_ray(hit, ls->wi) : spawn_ray_to(hit, ls->p_light);
    if (observer) observer->cast(RayKind::shadow, shadow);
    ++counts.shadow;
    if (scene.geometry().occluded(shadow)) return SampledSpectrum(0.0f);
  }
  const float light_pdf = choice.probability * ls->pdf;
  const float w = ls->delta || weighting == DirectLightWeighting::unit
                      ? 1.0f
                      : power_heuristic(light_pdf, point.bsdf->pdf(point.wo, wi, lambda));
  return f * ls->radiance * (w / light_pdf);
}

}  // namespace candela
