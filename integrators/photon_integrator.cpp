#include "integrators/photon_integrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <memory>
#include <numbers>
#include <sstream>
#include <tbb/blocked_range2d.h>
#include "parallel/parallel_for.h"

#include "geometry/ray_offset.h"
#include "integrators/probe_estimator.h"
#include "integrators/pass_wavelengths.h"
#include "integrators/wavelength_parameters.h"
#include "integrators/probe_passes.h"
#include "integrators/probe_points.h"
#include "integrators/probe_sampling.h"
#include "integrators/shadow_photon_hint.h"
#include "integrators/thread_limit.h"
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"

namespace candela {
namespace {

using Clock = std::chrono::steady_clock;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

glm::vec3 front_normal(const SurfaceHit& hit, const glm::vec3& toward) {
  return glm::dot(hit.geometric_normal, toward) >= 0.0f ? hit.geometric_normal : -hit.geometric_normal;
}

}  // namespace

PhotonIntegrator::PhotonIntegrator(const Scene& scene, PhotonMapSettings settings, bool caustic_map, bool global_map)
    : scene_(scene), settings_(settings), caustic_map_(caustic_map), global_map_(global_map) {
  const float r = scene.bounding_radius();
  global_radius_ = settings_.global_max_radius > 0.0f ? settings_.global_max_radius : 0.05f * r;
  caustic_radius_ = settings_.caustic_max_radius > 0.0f ? settings_.caustic_max_radius : 0.01f * r;
  probe_caustic_radius_ = settings_.caustic_max_radius > 0.0f ? settings_.caustic_max_radius : 0.05f * r;
}

std::string PhotonIntegrator::summary() const {
  return "photon mapping (Jensen): direct light by next-event estimation, specular by tracing, caustics from the "
         "caustic map, indirect diffuse by final gathering into the global map";
}

std::vector<IntegratorParameter> PhotonIntegrator::parameters() const {
  std::vector<IntegratorParameter> p = {
      {"max_depth", std::to_string(settings_.max_depth)},
      {"caustic_map", caustic_map_ ? "yes" : "no"},
      {"global_map", global_map_ ? "yes" : "no"},
      {"kernel", to_string(settings_.kernel)},
      {"gather_rays", std::to_string(settings_.gather_rays)},
      {"shadow_photons", settings_.shadow_photons ? "yes" : "no"},
  };
  if (settings_.kernel == PhotonKernel::cone) p.push_back({"cone_k", number(settings_.cone_k)});
  if (caustic_map_) {
    p.push_back({"caustic_photons_per_pass", std::to_string(settings_.caustic_photons)});
    p.push_back({"caustic_k", std::to_string(settings_.caustic_k)});
    p.push_back({"probe_caustic_k", std::to_string(settings_.probe_caustic_k)});
    p.push_back({"probe_caustic_max_radius_m", number(probe_caustic_radius_)});
    p.push_back({"caustic_max_radius_m", number(caustic_radius_)});
  }
  if (global_map_) {
    p.push_back({"global_photons_per_pass", std::to_string(settings_.global_photons)});
    p.push_back({"global_k", std::to_string(settings_.global_k)});
    p.push_back({"global_max_radius_m", number(global_radius_)});
  }
  add_wavelength_parameters(scene_.wavelengths(), p);
  return p;
}

std::string PhotonIntegrator::error_meaning() const {
  return "standard error of the mean of independent passes (noise only: the photon density estimate's bias, which "
         "more passes do not reduce, is not included)";
}

PhotonIntegrator::PassMaps PhotonIntegrator::build_pass(std::uint64_t seed, std::uint64_t pass) const {
  PassMaps maps;
  maps.lambda = pass_wavelengths(scene_.wavelengths(), seed, pass);
  const auto build = [&](PhotonMapKind kind, std::uint64_t count, int k, float radius, PhotonTraceStats& stats) {
    std::vector<Photon> photons =
        trace_photons(scene_, kind, count, settings_.max_depth, maps.lambda, seed, pass, stats);
    return PhotonMap{PhotonKdTree(std::move(photons)), k, radius, settings_.kernel, settings_.cone_k};
  };
  if (caustic_map_)
    maps.caustic = build(PhotonMapKind::caustic, settings_.caustic_photons, settings_.caustic_k, caustic_radius_,
                         maps.caustic_stats);
  if (global_map_)
    maps.global = build(PhotonMapKind::global, settings_.global_photons, settings_.global_k, global_radius_,
                        maps.global_stats);
  if (settings_.shadow_photons)
    maps.shadow = build(PhotonMapKind::shadow, settings_.shadow_photon_count, settings_.shadow_k, global_radius_,
                        maps.shadow_stats);
  return maps;
}

SampledSpectrum PhotonIntegrator::gathered(const PassMaps& maps, Ray ray, SampledWavelengths& lambda,
                                           SampleStream& stream, int depth, RayCounts& counts,
                                           std::vector<PhotonNeighbour>& scratch) const {
  SampledSpectrum beta(1.0f);
  for (; depth < settings_.max_depth; ++depth) {
    ++counts.bounce;
    auto hit = scene_.geometry().intersect(ray);
    if (!hit) break;  // light at infinity: direct (next-event) or caustic (caustic map), counted there
    HitBsdf hit_bsdf;
    const Bsdf* bsdf = bsdf_at(scene_.binding(hit->shape_index), *hit, lambda, hit_bsdf);
    if (!bsdf) break;
    const Frame frame = shading_frame(*hit);
    const glm::vec3 wo = frame.to_local(-ray.direction);
    if (!bsdf->is_specular()) {
      const ShadingPoint sp{&*hit, bsdf, frame, wo};
      return beta * photon_radiance(*maps.global, sp, front_normal(*hit, -ray.direction), lambda, scratch);
    }
    const float u_lobe = stream.next_1d();
    const auto bs = bsdf->sample(wo, u_lobe, stream.next_2d(), lambda);
    if (!bs || !(bs->pdf > 0.0f)) break;
    beta *= bs->weight();
    if (beta.is_black() || !beta.is_finite()) break;
    ray = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));
  }
  return SampledSpectrum(0.0f);
}

SampledSpectrum PhotonIntegrator::radiance(const PassMaps& maps, Ray ray, SampledWavelengths& lambda,
                                           SampleStream& stream, RayCounts& counts) const {
  SampledSpectrum L(0.0f), beta(1.0f);
  std::vector<PhotonNeighbour> scratch;
  for (int depth = 0; depth <= settings_.max_depth; ++depth) {
    ++(depth == 0 ? counts.camera : counts.bounce);
    auto hit = scene_.geometry().intersect(ray);
    if (!hit) {
      // Seen directly or through specular events only: nothing else samples it.
      for (const InfiniteLight* light : scene_.infinite_lights()) L += beta * light->radiance(ray.direction, lambda);
      break;
    }
    const ShapeBinding& binding = scene_.binding(hit->shape_index);
    if (binding.emitter) L += beta * binding.emitter->radiance(hit->geometric_normal, -ray.direction, hit->uv, lambda);
    if (!binding.bsdf || depth == settings_.max_depth) break;
    HitBsdf hit_bsdf;
    const Bsdf& bsdf = *bsdf_at(binding, *hit, lambda, hit_bsdf);
    const Frame frame = shading_frame(*hit);
    const glm::vec3 wo = frame.to_local(-ray.direction);
    if (bsdf.is_specular()) {
      const float u_lobe = stream.next_1d();
      const auto bs = bsdf.sample(wo, u_lobe, stream.next_2d(), lambda);
      if (!bs || !(bs->pdf > 0.0f)) break;
      beta *= bs->weight();
      if (beta.is_black() || !beta.is_finite()) break;
      ray = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));
      continue;
    }
    // The first non-specular point: the lecture's split of the reflected radiance.
    const ShadingPoint sp{&*hit, &bsdf, frame, wo};
    std::optional<ShadowPhotonHint> hint;
    if (maps.shadow) hint.emplace(maps.shadow->tree, maps.shadow->k, maps.shadow->max_radius);
    L += beta * estimate_direct_light(scene_, sp, lambda, stream, DirectLightWeighting::unit, counts, nullptr,
                                      hint ? &*hint : nullptr);
    const glm::vec3 n = front_normal(*hit, -ray.direction);
    if (maps.caustic) L += beta * photon_radiance(*maps.caustic, sp, n, lambda, scratch);
    if (maps.global && depth + 1 < settings_.max_depth && settings_.gather_rays > 0) {
      SampledSpectrum indirect(0.0f);
      for (int g = 0; g < settings_.gather_rays; ++g) {
        const float u_lobe = stream.next_1d();
        const auto bs = bsdf.sample(wo, u_lobe, stream.next_2d(), lambda);
        if (!bs || !(bs->pdf > 0.0f)) continue;
        const SampledSpectrum w = bs->weight();
        if (w.is_black()) continue;
        const Ray gather = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));
        indirect += w * gathered(maps, gather, lambda, stream, depth + 1, counts, scratch);
      }
      L += beta * indirect / static_cast<float>(settings_.gather_rays);
    }
    break;
  }
  return L;
}

RenderStats PhotonIntegrator::render(const Camera& camera, const RenderSettingsResolved& settings,
                                     Film& film, const RenderControl& control) const {
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto limit = thread_limit(settings.threads);
  RenderStats stats;
  stats.spp_requested = settings.spp;
  const int w = camera.width(), h = camera.height();
  // One pass per sample per pixel; a stop keeps whole passes (the first always runs).
  for (int pass = settings.first_sample; pass < settings.spp; ++pass) {
    if (pass > settings.first_sample && control.stop_requested(elapsed())) {
      stats.stopped_early = true;
      break;
    }
    const PassMaps maps = build_pass(settings.seed, static_cast<std::uint64_t>(pass));
    stats.rays.bounce += maps.caustic_stats.rays + maps.global_stats.rays + maps.shadow_stats.rays;
    std::atomic<std::uint64_t> camera_rays{0}, bounce_rays{0}, shadow_rays{0}, skipped{0};
    candela::parallel_for(tbb::blocked_range2d<int>(0, h, 16, 0, w, 16), [&](const tbb::blocked_range2d<int>& tile) {
      RayCounts rays;
      for (int y = tile.rows().begin(); y < tile.rows().end(); ++y)
        for (int x = tile.cols().begin(); x < tile.cols().end(); ++x) {
          const std::uint64_t pixel = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(w) + static_cast<std::uint64_t>(x);
          SampleStream stream(settings.seed, pixel, static_cast<std::uint64_t>(pass));
          SampledWavelengths lambda = maps.lambda;
          const glm::vec2 film_pos = glm::vec2(static_cast<float>(x), static_cast<float>(y)) + stream.pixel_offset();
          const CameraRay cr = camera.generate_ray(film_pos);
          Ray ray = cr.ray();
          film.add_sample(x, y, radiance(maps, ray, lambda, stream, rays), lambda);
        }
      camera_rays.fetch_add(rays.camera, std::memory_order_relaxed);
      bounce_rays.fetch_add(rays.bounce, std::memory_order_relaxed);
      shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
      skipped.fetch_add(rays.shadow_skipped, std::memory_order_relaxed);
    });
    stats.rays += RayCounts{camera_rays.load(), bounce_rays.load(), shadow_rays.load(), skipped.load()};
    ++stats.passes_completed;
    stats.paths += static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
    if (control.progress) control.progress(static_cast<double>(pass + 1 - settings.first_sample) / (settings.spp - settings.first_sample), elapsed());
  }
  stats.seconds = elapsed();
  return stats;
}

}  // namespace candela

namespace candela {

ProbeRun PhotonIntegrator::measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const {
  const auto limit = thread_limit(settings.threads);
  ProbeRun run;
  const std::vector<ProbePoint> points = enumerate_probe_points(probes, run);
  const std::vector<char> surface = surface_probe_flags(scene_, points);
  if (caustic_map_)
    for (std::size_t k = 0; k < points.size(); ++k)
      if (!points[k].luminance && !surface[k]) {
        auto& w = run.probes[points[k].probe].warnings;
        const std::string text =
            "a point of this probe is not on a surface: caustic light reaching it (through specular surfaces from "
            "the lights) is not estimated by the photon integrator (the caustic map records light on surfaces only)";
        if (std::find(w.begin(), w.end(), text) == w.end()) w.push_back(text);
      }
  const int m = std::max(1, settings_.probe_samples);
  run_probe_passes(points, settings, run, [&](std::uint64_t pass, std::vector<ProbePassValue>& values) {
    const PassMaps maps = build_pass(settings.seed, pass);
    candela::parallel_for(std::size_t{0}, points.size(), [&](std::size_t k) {
      const ProbePoint& q = points[k];
      std::vector<PhotonNeighbour> scratch;
      RayCounts counts;
      const std::uint64_t key = (static_cast<std::uint64_t>(q.probe) << 32) | q.index;
      double photopic = 0.0, scotopic = 0.0;
      const float err = probe_position_error(q.position, scene_.coordinate_magnitude());
      for (int j = 0; j < m; ++j) {
        SampleStream stream(settings.seed, key, pass * static_cast<std::uint64_t>(m) + static_cast<std::uint64_t>(j));
        SampledWavelengths lambda = maps.lambda;
        SampledSpectrum v(0.0f);
        if (q.luminance) {
          const Ray ray = probe_cone_ray(q.position, q.direction, q.aperture, err, stream.pixel_offset());
          v = radiance(maps, ray, lambda, stream, counts);
        } else {
          v = probe_direct_irradiance(scene_, q.position, q.normal, err, lambda, stream);
          if (maps.global && settings_.max_depth >= 2) {
            const glm::vec3 local = sample_cosine_hemisphere(stream.pixel_offset());
            if (local.z > 0.0f) {
              Ray ray;
              ray.direction = glm::normalize(Frame::from_normal(q.normal).to_world(local));
              ray.origin = offset_ray_origin(q.position, q.normal, err, ray.direction);
              v += gathered(maps, ray, lambda, stream, 1, counts, scratch) * std::numbers::pi_v<float>;
            }
          }
        }
        photopic += estimate_photometric(v, lambda, Vision::photopic);
        scotopic += estimate_photometric(v, lambda, Vision::scotopic);
      }
      photopic /= m, scotopic /= m;
      if (maps.caustic && surface[k]) {
        const SampledSpectrum e = photon_irradiance(*maps.caustic, q.position, q.normal, maps.lambda, scratch,
                                                    settings_.probe_caustic_k, probe_caustic_radius_);
        photopic += estimate_photometric(e, maps.lambda, Vision::photopic);
        scotopic += estimate_photometric(e, maps.lambda, Vision::scotopic);
      }
      values[k] = {photopic, scotopic};
    });
  });
  return run;
}

}  // namespace candela
