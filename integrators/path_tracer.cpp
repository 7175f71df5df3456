#include "integrators/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/ray_offset.h"

namespace candela {

SampledSpectrum PathTracer::radiance(Ray ray, SampledWavelengths& lambda, SampleStream& stream) const {
  SampledSpectrum L(0.0f), beta(1.0f);
  bool specular_bounce = false;
  float prev_bsdf_pdf = 0.0f;
  LightSampleContext prev_ctx;
  const LightSampler& sampler = scene_.light_sampler();

  for (int depth = 0;; ++depth) {
    const auto hit = scene_.geometry().intersect(ray);
    if (!hit) {
      if (const auto* env = scene_.environment()) {
        const SampledSpectrum le = env->radiance(lambda);
        if (depth == 0 || specular_bounce) {
          L += beta * le;
        } else {
          const float light_pdf = sampler.probability(scene_.light_index(env)) * env->pdf_li(prev_ctx, ray.direction);
          L += beta * le * power_heuristic(prev_bsdf_pdf, light_pdf);
        }
      }
      break;
    }
    const ShapeBinding& binding = scene_.geometry().shape_count() ? scene_.binding(hit->shape_index) : ShapeBinding{};
    if (binding.emitter) {
      const SampledSpectrum le = binding.emitter->radiance(hit->geometric_normal, -ray.direction, lambda);
      if (!le.is_black()) {
        if (depth == 0 || specular_bounce) {
          L += beta * le;
        } else {
          const float light_pdf = sampler.probability(scene_.light_index(binding.emitter)) *
                                  binding.emitter->pdf_li(prev_ctx, hit->position, hit->geometric_normal);
          L += beta * le * power_heuristic(prev_bsdf_pdf, light_pdf);
        }
      }
    }
    if (depth >= settings_.max_depth || !binding.bsdf) break;

    const Bsdf& bsdf = *binding.bsdf;
    const Frame frame = Frame::from_shading(hit->shading_normal, hit->geometric_normal, hit->tangent);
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
    if (beta.is_black() || !beta.is_finite()) break;
    specular_bounce = bs->delta;
    prev_bsdf_pdf = bs->pdf;
    prev_ctx = ctx;
    ray = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));

    if (depth + 1 >= settings_.roulette_depth) {
      const float q = std::max(0.05f, 1.0f - beta.max_value());
      if (stream.next_1d() < q) break;
      beta /= 1.0f - q;
    }
  }
  return L;
}

}  // namespace candela
