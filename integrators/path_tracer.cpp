#include "integrators/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/ray_offset.h"

namespace candela {
namespace {
// A scattering vertex draws, after begin_vertex and in this order: next-event estimation's light choice (set 1)
// and light point (2), the BSDF's lobe (3) and direction (4), then roulette (5); numbered as
// SampleStream::prefetch counts them. A specular vertex skips next-event estimation, so its sets shift down by
// two and only the light-point prefetch is used (as its direction): slower, never different values.
constexpr int kLightPointSet = 2, kDirectionSet = 4;
}  // namespace

PathTracer::PathTracer(const Scene& scene, PathTracerSettings settings) : scene_(scene), settings_(settings) {
  const LightSampler& sampler = scene_.light_sampler();
  emitter_probability_.assign(scene_.geometry().shape_count(), 0.0f);
  emitter_light_.assign(scene_.geometry().shape_count(), 0);
  for (std::uint32_t i = 0; i < emitter_probability_.size(); ++i)
    if (const AreaLight* emitter = scene_.binding(i).emitter) {
      emitter_light_[i] = scene_.light_index(emitter);
      emitter_probability_[i] = sampler.probability(emitter_light_[i]);
    }
  for (const InfiniteLight* light : scene_.infinite_lights()) {
    infinite_light_.push_back(scene_.light_index(light));
    infinite_probability_.push_back(sampler.probability(infinite_light_.back()));
  }
}

float PathTracer::emitter_choice_probability(std::uint32_t shape, const LightSampleContext& ctx) const {
  const LightSampler& sampler = scene_.light_sampler();
  return sampler.spatial() ? sampler.probability(ctx, emitter_light_[shape]) : emitter_probability_[shape];
}

float PathTracer::infinite_choice_probability(std::size_t i, const LightSampleContext& ctx) const {
  const LightSampler& sampler = scene_.light_sampler();
  return sampler.spatial() ? sampler.probability(ctx, infinite_light_[i]) : infinite_probability_[i];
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

  for (int depth = 0;; ++depth) {
    stream.begin_vertex(depth);  // this vertex's sample sets, whatever the earlier vertices drew
    // The vertex's two 2-D sets are computed now, while the ray is cast, rather than on the critical path after
    // the hit (the same values either way).
    if (depth < settings_.max_depth) {
      stream.prefetch(kLightPointSet);
      stream.prefetch(kDirectionSet);
    }
    if (observer) observer->cast(depth == 0 ? RayKind::camera : RayKind::bounce, ray);
    ++(depth == 0 ? counts.camera : counts.bounce);
    auto hit = scene_.geometry().intersect(ray);
    if (!hit) {
      // Every light at infinity, each MIS-weighted against its own next-event estimate.
      const auto& infinite = scene_.infinite_lights();
      for (std::size_t i = 0; i < infinite.size(); ++i) {
        const SampledSpectrum le = infinite[i]->radiance(ray.direction, lambda);
        if (depth == 0 || specular_bounce) {
          L += beta * le;
        } else {
          const float light_pdf = infinite_choice_probability(i, prev_ctx) * infinite[i]->pdf_li(prev_ctx, ray.direction);
          L += beta * le * power_heuristic(prev_bsdf_pdf, light_pdf);
        }
      }
      break;
    }
    const ShapeBinding& binding = scene_.binding(hit->shape_index);  // a hit means there are shapes
    if (binding.emitter) {
      const SampledSpectrum le = binding.emitter->radiance(hit->geometric_normal, -ray.direction, hit->uv, lambda);
      if (!le.is_black()) {
        if (depth == 0 || specular_bounce) {
          L += beta * le;
        } else {
          const float light_pdf = emitter_choice_probability(hit->shape_index, prev_ctx) *
                                  binding.emitter->pdf_li(prev_ctx, hit->position, hit->geometric_normal);
          L += beta * le * power_heuristic(prev_bsdf_pdf, light_pdf);
        }
      }
    }
    if (depth >= settings_.max_depth || !binding.bsdf) break;

    HitBsdf hit_bsdf;
    // A plain Lambert's reflectance is looked up once for this vertex's eval and sample (same values).
    const Bsdf& bsdf = binding.lambert ? lambert_at(binding, lambda, hit_bsdf) : *bsdf_at(binding, *hit, lambda, hit_bsdf);
    const Frame frame = shading_frame(*hit);
    const glm::vec3 wo = frame.to_local(-ray.direction);
    const LightSampleContext ctx{hit->position, hit->geometric_normal};  // for the MIS weight of the next emitter hit

    // Next-event estimation.
    if (!bsdf.is_specular())
      L += beta * estimate_direct_light(scene_, ShadingPoint{&*hit, &bsdf, frame, wo}, lambda, stream,
                                        DirectLightWeighting::mis, counts, observer);

    // BSDF sampling for the next vertex.
    // A BSDF of one lobe ignores u_lobe: its dimension is skipped, not computed (the same later samples).
    const float u_lobe = bsdf.uses_lobe_sample() ? stream.next_1d() : (stream.skip_1d(), 0.0f);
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
