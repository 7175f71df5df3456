#include "integrators/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/ray_offset.h"

namespace candela {
namespace {

// The shading frame at a hit. SurfaceHit's shading normal is unit and its
// tangent unit and orthogonal to it (the geometry builds them with
// Frame::from_normal_tangent); when they are so to float precision the frame
// is taken as it is, which is what Frame::from_shading would return up to
// rounding, without its two normalisations. Anything else goes through
// from_shading, which repairs it.
Frame shading_frame(const SurfaceHit& hit) {
  const glm::vec3& n = hit.shading_normal;
  const glm::vec3& t = hit.tangent;
  constexpr float kTolerance = 1e-6f;  // a few float ulps of 1
  const float nn = glm::dot(n, n), tt = glm::dot(t, t), nt = glm::dot(n, t);
  if (std::abs(nn - 1.0f) <= kTolerance && std::abs(tt - 1.0f) <= kTolerance && std::abs(nt) <= kTolerance)
    return Frame{t, glm::cross(n, t), n};
  return Frame::from_shading(n, hit.geometric_normal, t);
}

}  // namespace

PathTracer::PathTracer(const Scene& scene, PathTracerSettings settings) : scene_(scene), settings_(settings) {
  const LightSampler& sampler = scene_.light_sampler();
  emitter_probability_.assign(scene_.geometry().shape_count(), 0.0f);
  for (std::uint32_t i = 0; i < emitter_probability_.size(); ++i)
    if (const AreaLight* emitter = scene_.binding(i).emitter)
      emitter_probability_[i] = sampler.probability(scene_.light_index(emitter));
  for (const InfiniteLight* light : scene_.infinite_lights())
    infinite_probability_.push_back(sampler.probability(scene_.light_index(light)));
}

SampledSpectrum PathTracer::radiance(Ray ray, SampledWavelengths& lambda, SampleStream& stream) const {
  RayCounts counts;
  return radiance(ray, lambda, stream, counts, nullptr);
}

SampledSpectrum PathTracer::radiance(Ray ray, SampledWavelengths& lambda, SampleStream& stream, RayCounts& counts,
                                     RayObserver* observer) const {
  SampledSpectrum L(0.0f), beta(1.0f);
  bool specular_bounce = false;
  float prev_bsdf_pdf = 0.0f;
  // The product of eta'^2 over the refractions so far: beta times it is the throughput without the radiance
  // scaling of refraction, which Russian roulette looks at (pbrt-v4's etaScale, section 13.3).
  float eta_scale = 1.0f;
  LightSampleContext prev_ctx;
  const LightSampler& sampler = scene_.light_sampler();

  for (int depth = 0;; ++depth) {
    if (observer) observer->cast(depth == 0 ? RayKind::camera : RayKind::bounce, ray);
    ++(depth == 0 ? counts.camera : counts.bounce);
    const auto hit = scene_.geometry().intersect(ray);
    if (!hit) {
      // Every light at infinity, each MIS-weighted against its own next-event estimate.
      const auto& infinite = scene_.infinite_lights();
      for (std::size_t i = 0; i < infinite.size(); ++i) {
        const SampledSpectrum le = infinite[i]->radiance(ray.direction, lambda);
        if (depth == 0 || specular_bounce) {
          L += beta * le;
        } else {
          const float light_pdf = infinite_probability_[i] * infinite[i]->pdf_li(prev_ctx, ray.direction);
          L += beta * le * power_heuristic(prev_bsdf_pdf, light_pdf);
        }
      }
      break;
    }
    const ShapeBinding& binding = scene_.binding(hit->shape_index);  // a hit means there are shapes
    if (binding.emitter) {
      const SampledSpectrum le = binding.emitter->radiance(hit->geometric_normal, -ray.direction, lambda);
      if (!le.is_black()) {
        if (depth == 0 || specular_bounce) {
          L += beta * le;
        } else {
          const float light_pdf = emitter_probability_[hit->shape_index] *
                                  binding.emitter->pdf_li(prev_ctx, hit->position, hit->geometric_normal);
          L += beta * le * power_heuristic(prev_bsdf_pdf, light_pdf);
        }
      }
    }
    if (depth >= settings_.max_depth || !binding.bsdf) break;

    const Bsdf& bsdf = *binding.bsdf;
    const Frame frame = shading_frame(*hit);
    const glm::vec3 wo = frame.to_local(-ray.direction);
    const LightSampleContext ctx{hit->position, hit->geometric_normal};

    // Next-event estimation.
    if (!bsdf.is_specular() && sampler.size() > 0) {
      const auto choice = sampler.sample(stream.next_1d());
      const glm::vec2 u_light = stream.next_2d();
      if (choice.light && choice.probability > 0.0f) {
        const auto ls = choice.light->sample_li(ctx, u_light, lambda);
        if (ls && ls->pdf > 0.0f) {
          const glm::vec3 wi = frame.to_local(ls->wi);
          const SampledSpectrum f = bsdf.eval(wo, wi, lambda) * abs_cos_theta(wi);
          if (!f.is_black()) {
            const Ray shadow = std::isinf(ls->distance) ? spawn_ray(*hit, ls->wi) : spawn_ray_to(*hit, ls->p_light);
            if (observer) observer->cast(RayKind::shadow, shadow);
            ++counts.shadow;
            if (!scene_.geometry().occluded(shadow)) {
              const float light_pdf = choice.probability * ls->pdf;
              const float w = ls->delta ? 1.0f : power_heuristic(light_pdf, bsdf.pdf(wo, wi, lambda));
              L += beta * f * ls->radiance * (w / light_pdf);
            }
          }
        }
      }
    }

    // BSDF sampling for the next vertex.
    const float u_lobe = stream.next_1d();
    const glm::vec2 u_dir = stream.next_2d();
    const auto bs = bsdf.sample(wo, u_lobe, u_dir, lambda);
    if (!bs || !(bs->pdf > 0.0f)) break;
    beta *= bs->weight();
    eta_scale *= bs->eta * bs->eta;
    if (beta.is_black() || !beta.is_finite()) break;
    specular_bounce = bs->delta;
    prev_bsdf_pdf = bs->pdf;
    prev_ctx = ctx;
    ray = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));

    if (depth + 1 >= settings_.roulette_depth) {
      const float m = beta.max_value() * eta_scale;
      if (m < settings_.roulette_threshold) {
        const float survive = m / settings_.roulette_threshold;
        if (!(stream.next_1d() < survive)) break;
        beta /= survive;
      }
    }
  }
  return L;
}

}  // namespace candela
