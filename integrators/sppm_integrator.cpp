#include "integrators/sppm_integrator.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>
#include <tbb/blocked_range.h>
#include "parallel/parallel_for.h"

#include "geometry/ray_offset.h"
#include "integrators/next_event.h"
#include "integrators/pass_wavelengths.h"
#include "integrators/wavelength_parameters.h"
#include "integrators/photon_density.h"
#include "integrators/photon_tracer.h"
#include "integrators/probe_estimator.h"
#include "integrators/probe_passes.h"
#include "integrators/probe_points.h"
#include "integrators/probe_sampling.h"
#include "integrators/progressive_radius.h"
#include "integrators/thread_limit.h"
#include "integrators/visible_point_grid.h"
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"

namespace candela {
namespace {

using Clock = std::chrono::steady_clock;
constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kNormalCosine = 0.9f;  // the normal test, as in photon_density.cpp

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A visible point of one pass, as the photons' splat reads and writes it: 88 bytes, the normal test's data in the
// first 16. Its position and radius are the grid's inputs and kept apart (PassPoints); the path's throughput to it
// is the sample's (PassSample::weight), read only when the pass is finished. Its wavelengths are the pass's, or
// the pass's with the secondaries terminated (a dispersive event on the way): one flag.
struct VisiblePoint {
  glm::vec3 normal{0.0f};            // geometric, on the side the sample looks from
  std::uint32_t hero_only = 0;       // 1: the sample's wavelengths had their secondaries terminated
  Frame frame;
  glm::vec3 wo{0.0f};
  const Bsdf* bsdf = nullptr;  // null: an irradiance point (a probe on a surface)
  std::array<float, kSpectrumSamples> tau{};  // sum of f Phi, added in photon order
};
static_assert(sizeof(VisiblePoint) <= 88, "VisiblePoint grew");

// One sample of a pass: what it gathered on its way (emission, direct light) and its visible point, if any.
struct PassSample {
  SampledSpectrum partial{0.0f};
  SampledSpectrum weight{1.0f};  // the path's throughput to its visible point
  SampledWavelengths lambda;
  std::int32_t visible = -1;     // its slot in PassPoints, if it has a visible point
};

// The visible points of a pass, one slot per sample (slot i is sample i's, used or not), kept from pass to pass so
// that nothing is reallocated: a pass's memory is its sample count times (sizeof(VisiblePoint) + 16 bytes) plus
// the grid. A slot without a visible point has radius 0, which the grid leaves out.
struct PassPoints {
  std::vector<VisiblePoint> points;
  std::vector<glm::vec3> positions;
  std::vector<float> radii;
  void resize(std::size_t n) {
    points.resize(n);
    positions.resize(n);
    radii.resize(n);
  }
  std::size_t bytes() const {
    return points.capacity() * sizeof(VisiblePoint) + positions.capacity() * sizeof(glm::vec3) +
           radii.capacity() * sizeof(float);
  }
  // Sample i's visible point; its radius is set by the caller.
  void set(std::size_t i, const glm::vec3& position, const VisiblePoint& v) {
    points[i] = v;
    positions[i] = position;
  }
};

// What trace_to_visible found. distance: the path length to the visible point (for pixel footprints).
struct Traced {
  SampledSpectrum partial{0.0f};
  SampledSpectrum weight{1.0f};
  glm::vec3 position{0.0f};
  VisiblePoint visible;
  bool found = false;
  float distance = 0.0f;
};

// Follows ray through specular events to its first non-specular point: emission met on the way (from the first
// hit on when first_emission, else only after a specular event), next-event estimation there, and the visible
// point.
void trace_to_visible(const Scene& scene, Ray ray, SampledWavelengths& lambda, SampleStream& stream, int max_depth,
                      bool first_emission, RayCounts& counts, Traced& t) {
  SampledSpectrum beta(1.0f);
  for (int depth = 0; depth <= max_depth; ++depth) {
    ++counts.bounce;
    const bool count_emission = first_emission || depth > 0;
    auto hit = scene.geometry().intersect(ray);
    if (!hit) {
      if (count_emission)
        for (const InfiniteLight* light : scene.infinite_lights()) t.partial += beta * light->radiance(ray.direction, lambda);
      break;
    }
    t.distance += glm::length(hit->position - ray.origin);
    const ShapeBinding& binding = scene.binding(hit->shape_index);
    if (binding.emitter && count_emission)
      t.partial += beta * binding.emitter->radiance(hit->geometric_normal, -ray.direction, hit->uv, lambda);
    if (!binding.bsdf || depth == max_depth) break;
    HitBsdf hit_bsdf;
    const Bsdf* bsdf = bsdf_at(binding, *hit, lambda, hit_bsdf);
    const Frame frame = shading_frame(*hit);
    const glm::vec3 wo = frame.to_local(-ray.direction);
    if (bsdf->is_specular()) {
      const float u_lobe = stream.next_1d();
      const auto bs = bsdf->sample(wo, u_lobe, stream.next_2d(), lambda);
      if (!bs || !(bs->pdf > 0.0f)) break;
      beta *= bs->weight();
      if (beta.is_black() || !beta.is_finite()) break;
      ray = spawn_ray(*hit, glm::normalize(frame.to_world(bs->wi)));
      continue;
    }
    const ShadingPoint sp{&*hit, bsdf, frame, wo};
    t.partial += beta * estimate_direct_light(scene, sp, lambda, stream, DirectLightWeighting::unit, counts);
    VisiblePoint& v = t.visible;
    v.normal = glm::dot(hit->geometric_normal, -ray.direction) >= 0.0f ? hit->geometric_normal : -hit->geometric_normal;
    v.hero_only = lambda.secondary_terminated() ? 1u : 0u;
    v.frame = frame;
    v.wo = wo;
    t.position = hit->position;
    if (binding.textured) {
      // The BSDF here lives only as long as hit_bsdf, and a non-specular textured point is a SampledLambert:
      // its reflectance goes into the path weight and the point keeps a white Lambert (the same product f Phi).
      static const SampledLambert white(SampledSpectrum(1.0f));
      t.weight = beta * std::get<SampledLambert>(hit_bsdf.bsdf).reflectance();
      v.bsdf = &white;
    } else {
      v.bsdf = binding.bsdf;
      t.weight = beta;
    }
    t.found = true;
    break;
  }
}

// A pass's wavelengths as its visible points hold them (VisiblePoint::hero_only).
struct PassLambda {
  SampledWavelengths full, hero;
  explicit PassLambda(const SampledWavelengths& lambda) : full(lambda), hero(lambda) { hero.terminate_secondary(); }
  const SampledWavelengths& of(const VisiblePoint& v) const { return v.hero_only ? hero : full; }
};

// What one photon adds to one visible point.
struct Contribution {
  std::uint32_t point;
  std::array<float, kSpectrumSamples> value;
};

// The contributions of a block of photons to the visible points within their radius, in photon order.
void splat(std::span<const Photon> photons, const VisiblePointGrid& grid, const std::vector<VisiblePoint>& points,
           const PassLambda& lambdas, std::vector<Contribution>& out) {
  for (const Photon& ph : photons) {
    const glm::vec3 incoming = ph.incoming(), n = ph.normal();
    grid.for_each_near(ph.position, [&](std::uint32_t j) {
      const VisiblePoint& v = points[j];
      // The normal test alone decides the side: a photon's incoming direction lies in its own surface's front
      // hemisphere, and testing it against the visible point's normal instead would drop grazing photons where
      // the surface curves (a 2 % deficit inside a sphere at r = 0.25 R).
      if (glm::dot(n, v.normal) < kNormalCosine) return;
      const SampledWavelengths& lambda = lambdas.of(v);
      SampledSpectrum value = photon_power_at(ph, lambda);
      if (v.bsdf) value *= v.bsdf->eval(v.wo, v.frame.to_local(incoming), lambda);
      if (!value.is_black()) out.push_back({j, value.values()});
    });
  }
}

// The photons of a pass into the visible points (through the grid); returns the rays the photons cast. The
// blocks are traced and looked up in parallel, and their contributions added in block order, so the sums (and
// the image) do not depend on the thread count; the contributions of a pass are its only extra memory (about
// 20 bytes per photon and point it reaches).
std::uint64_t gather_photons(const Scene& scene, PassPoints& pp, std::uint64_t photons, int max_depth,
                             const SampledWavelengths& lambda, std::uint64_t seed, std::uint64_t pass,
                             VisiblePointGrid& grid) {
  grid.build(pp.positions, pp.radii);
  if (grid.empty()) return 0;  // nothing to gather into: no photons needed
  const PassLambda lambdas(lambda);
  PhotonTraceStats stats;
  std::vector<std::vector<Contribution>> blocks((photons + kPhotonBlock - 1) / kPhotonBlock);
  for_each_photon_block(
      scene, PhotonMapKind::indirect, photons, max_depth, lambda, seed, pass,
      [&](std::uint64_t b, std::span<const Photon> block) { splat(block, grid, pp.points, lambdas, blocks[b]); },
      stats);
  for (auto& block : blocks) {
    for (const Contribution& c : block)
      for (std::size_t i = 0; i < c.value.size(); ++i) pp.points[c.point].tau[i] += c.value[i];
    std::vector<Contribution>().swap(block);
  }
  return stats.rays;
}

SampledSpectrum finish(const PassSample& s, const PassPoints& pp) {
  if (s.visible < 0) return s.partial;
  const std::size_t i = static_cast<std::size_t>(s.visible);
  const float radius = pp.radii[i];
  const float area = kPi * radius * radius;
  return s.partial + s.weight * SampledSpectrum(pp.points[i].tau) / area;
}

}  // namespace

std::size_t SppmIntegrator::image_bytes_per_pixel() {
  constexpr std::size_t grid = 20 + 2 * sizeof(std::uint32_t);  // a 20 B grid point and about two table slots
  return sizeof(PassSample) + sizeof(VisiblePoint) + sizeof(glm::vec3) + sizeof(float) + grid;
}

SppmIntegrator::SppmIntegrator(const Scene& scene, SppmSettings settings) : scene_(scene), settings_(settings) {
  probe_radius_ = settings_.initial_radius_m > 0.0f ? settings_.initial_radius_m : 0.02f * scene.bounding_radius();
}

std::string SppmIntegrator::summary() const {
  return "progressive photon mapping (SPPM, memoryless radius sequence): visible points from camera or probe paths "
         "each pass, direct light by next-event estimation, all other light from photons splatted into the visible "
         "points through a hash grid";
}

std::vector<IntegratorParameter> SppmIntegrator::parameters() const {
  std::vector<IntegratorParameter> p = {{"alpha", number(settings_.alpha)},
          {"photons_per_pass", settings_.photons ? std::to_string(settings_.photons) : "image pixels (images), 100000 (probes)"},
          {"initial_radius_pixels", number(settings_.initial_radius_pixels)},
          {"probe_initial_radius_m", number(probe_radius_)},
          {"probe_samples", std::to_string(settings_.probe_samples)},
          {"max_depth", std::to_string(settings_.max_depth)}};
  add_wavelength_parameters(scene_.wavelengths(), p);
  return p;
}

std::string SppmIntegrator::error_meaning() const {
  return "standard error of the mean of independent passes (noise; the density estimate's bias falls with the "
         "radius as the passes go on but is not included; probes report a bias estimate beside it)";
}

RenderStats SppmIntegrator::render(const Camera& camera, const RenderSettingsResolved& settings, Film& film,
                                   const RenderControl& control) const {
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const auto limit = thread_limit(settings.threads);
  RenderStats stats;
  stats.spp_requested = settings.spp;
  const int w = camera.width(), h = camera.height();
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const std::uint64_t photons = settings_.photons ? settings_.photons : std::max<std::uint64_t>(pixels, 10000);
  // The angle one pixel subtends at the image centre (perspective), or its width (orthographic: parallel rays).
  const bool orthographic = camera.projection() == Projection::orthographic;
  const float pixel_width = orthographic ? camera.pixel_size() : 0.0f;
  const glm::vec2 centre(0.5f * static_cast<float>(w), 0.5f * static_cast<float>(h));
  const float pixel_angle = std::acos(std::clamp(
      glm::dot(camera.generate_ray(centre).direction, camera.generate_ray(centre + glm::vec2(1.0f, 0.0f)).direction),
      -1.0f, 1.0f));
  std::vector<PassSample> samples(pixels);
  PassPoints points;
  points.resize(pixels);
  VisiblePointGrid grid;
  for (int pass = settings.first_sample; pass < settings.spp; ++pass) {
    if (pass > settings.first_sample && control.stop_requested(elapsed())) {
      stats.stopped_early = true;
      break;
    }
    const SampledWavelengths lambda = pass_wavelengths(scene_.wavelengths(), settings.seed, static_cast<std::uint64_t>(pass));
    const float scale = static_cast<float>(std::sqrt(progressive_radius2_scale(static_cast<std::uint64_t>(pass), settings_.alpha)));
    std::atomic<std::uint64_t> camera_rays{0}, bounce_rays{0}, shadow_rays{0};
    candela::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
      RayCounts rays;
      for (std::size_t p = r.begin(); p < r.end(); ++p) {
        const int x = static_cast<int>(p % static_cast<std::size_t>(w)), y = static_cast<int>(p / static_cast<std::size_t>(w));
        SampleStream stream(settings.seed, p, static_cast<std::uint64_t>(pass));
        SampledWavelengths l = lambda;
        const CameraRay cr = camera.generate_ray(glm::vec2(static_cast<float>(x), static_cast<float>(y)) + stream.pixel_offset());
        Ray ray = cr.ray();
        ++rays.camera;
        Traced t;
        trace_to_visible(scene_, ray, l, stream, settings_.max_depth, true, rays, t);
        --rays.bounce;  // the first segment was the camera ray
        PassSample& s = samples[p];
        s.partial = t.partial;
        s.lambda = l;
        s.visible = -1;
        points.radii[p] = 0.0f;
        if (t.found) {
          const float radius = orthographic ? settings_.initial_radius_pixels * pixel_width * scale
                                            : settings_.initial_radius_pixels * pixel_angle * t.distance * scale;
          if (radius > 0.0f) {
            s.visible = static_cast<std::int32_t>(p);
            s.weight = t.weight;
            points.set(p, t.position, t.visible);
            points.radii[p] = radius;
          }
        }
      }
      camera_rays.fetch_add(rays.camera, std::memory_order_relaxed);
      bounce_rays.fetch_add(rays.bounce, std::memory_order_relaxed);
      shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
    });
    const std::uint64_t photon_rays = gather_photons(scene_, points, photons, settings_.max_depth, lambda, settings.seed,
                                                     static_cast<std::uint64_t>(pass), grid);
    candela::parallel_for(tbb::blocked_range<int>(0, h, 8), [&](const tbb::blocked_range<int>& rows) {
      for (int y = rows.begin(); y < rows.end(); ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t p = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
          film.add_sample(x, y, finish(samples[p], points), samples[p].lambda);
        }
    });
    {
      SppmPassMemory m;
      m.visible_points = grid.size();
      m.bytes_per_visible_point = sizeof(VisiblePoint);
      m.visible_point_bytes = points.bytes();  // a slot per pixel, with the grid's inputs
      m.per_pixel_bytes = samples.capacity() * sizeof(PassSample);
      m.grid_bytes = grid.bytes();
      std::lock_guard lock(memory_mutex_);
      if (pass == settings.first_sample || m.total() > memory_.total()) memory_ = m;
    }
    stats.rays += RayCounts{camera_rays.load(), bounce_rays.load() + photon_rays, shadow_rays.load(), 0};
    ++stats.passes_completed;
    stats.paths += pixels;
    if (control.progress) control.progress(static_cast<double>(pass + 1 - settings.first_sample) / (settings.spp - settings.first_sample), elapsed());
  }
  stats.seconds = elapsed();
  return stats;
}

ProbeRun SppmIntegrator::measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const {
  const auto limit = thread_limit(settings.threads);
  ProbeRun run;
  const std::vector<ProbePoint> points = enumerate_probe_points(probes, run);
  const std::vector<char> surface = surface_probe_flags(scene_, points);
  const int m = std::max(1, settings_.probe_samples);
  const std::uint64_t photons = settings_.photons ? settings_.photons : 100'000;
  VisiblePointGrid grid;
  // Sample j of point k: samples[k * (m + 1) + j]; j = m is a surface probe's own irradiance point.
  const std::size_t per_point = static_cast<std::size_t>(m) + 1;
  std::vector<PassSample> samples(points.size() * per_point);
  PassPoints visible;
  visible.resize(samples.size());
  const auto radius2_scale = [&](std::uint64_t pass) { return progressive_radius2_scale(pass, settings_.alpha); };
  run_probe_passes(points, settings, run, [&](std::uint64_t pass, std::vector<ProbePassValue>& values) {
    const SampledWavelengths lambda = pass_wavelengths(scene_.wavelengths(), settings.seed, pass);
    const double t = progressive_radius2_scale(pass, settings_.alpha);
    const float radius = probe_radius_ * static_cast<float>(std::sqrt(t));
    candela::parallel_for(std::size_t{0}, points.size(), [&](std::size_t k) {
      const ProbePoint& q = points[k];
      RayCounts counts;
      const std::uint64_t key = (static_cast<std::uint64_t>(q.probe) << 32) | q.index;
      const float err = probe_position_error(q.position, scene_.coordinate_magnitude());
      for (int j = 0; j < m; ++j) {
        PassSample& s = samples[k * per_point + static_cast<std::size_t>(j)];
        SampleStream stream(settings.seed, key, pass * static_cast<std::uint64_t>(m) + static_cast<std::uint64_t>(j));
        SampledWavelengths l = lambda;
        s.partial = SampledSpectrum(0.0f);
        s.visible = -1;
        Ray ray;
        bool trace = true;
        if (q.luminance) {
          ray = probe_cone_ray(q.position, q.direction, q.aperture, err, stream.pixel_offset());
        } else {
          // Direct light at the probe: next-event estimation to every light.
          s.partial += probe_direct_irradiance(scene_, q.position, q.normal, err, l, stream);
          // On a surface the probe gathers photons itself; in free space a cosine-weighted ray finds a visible point
          // whose reflected radiance, times pi, is the rest of the irradiance.
          trace = !surface[k];
          if (trace) {
            const glm::vec3 local = sample_cosine_hemisphere(stream.pixel_offset());
            ray.direction = glm::normalize(Frame::from_normal(q.normal).to_world(local));
            ray.origin = offset_ray_origin(q.position, q.normal, err, ray.direction);
          }
        }
        if (trace) {
          Traced tr;
          trace_to_visible(scene_, ray, l, stream, settings_.max_depth, q.luminance, counts, tr);
          const float factor = q.luminance ? 1.0f : kPi;
          s.partial += tr.partial * factor;
          if (tr.found) {
            const std::size_t i = k * per_point + static_cast<std::size_t>(j);
            s.visible = static_cast<std::int32_t>(i);
            s.weight = tr.weight * factor;
            visible.set(i, tr.position, tr.visible);
          }
        }
        s.lambda = l;
        visible.radii[k * per_point + static_cast<std::size_t>(j)] = s.visible >= 0 ? radius : 0.0f;
      }
      PassSample& own = samples[k * per_point + static_cast<std::size_t>(m)];
      own.partial = SampledSpectrum(0.0f);
      own.lambda = lambda;
      own.visible = -1;
      const std::size_t i = k * per_point + static_cast<std::size_t>(m);
      visible.radii[i] = 0.0f;
      if (surface[k]) {
        VisiblePoint v;
        v.normal = q.normal;
        own.visible = static_cast<std::int32_t>(i);
        own.weight = SampledSpectrum(1.0f);
        visible.set(i, q.position, v);
        visible.radii[i] = radius;
      }
    });
    gather_photons(scene_, visible, photons, settings_.max_depth, lambda, settings.seed, pass, grid);
    for (std::size_t k = 0; k < points.size(); ++k) {
      double photopic = 0.0, scotopic = 0.0;
      for (int j = 0; j < m; ++j) {
        const PassSample& s = samples[k * per_point + static_cast<std::size_t>(j)];
        const SampledSpectrum v = finish(s, visible);
        photopic += estimate_photometric(v, s.lambda, Vision::photopic) / m;
        scotopic += estimate_photometric(v, s.lambda, Vision::scotopic) / m;
      }
      const PassSample& own = samples[k * per_point + static_cast<std::size_t>(m)];
      if (own.visible >= 0) {
        const SampledSpectrum e = finish(own, visible);
        photopic += estimate_photometric(e, own.lambda, Vision::photopic);
        scotopic += estimate_photometric(e, own.lambda, Vision::scotopic);
      }
      values[k] = {photopic, scotopic};
    }
  }, radius2_scale);
  return run;
}

}  // namespace candela
