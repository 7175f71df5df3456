#include "bench/minimal_path_tracer.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <variant>

#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "materials/hemisphere_sampling.h"
#include "materials/lambert.h"

namespace candela::bench {
namespace {

// PCG32 (O'Neill 2014, the minimal "pcg32_random_r"): one stream per pixel.
struct Pcg32 {
  std::uint64_t state, inc;
  Pcg32(std::uint64_t seed, std::uint64_t stream) : state(0), inc((stream << 1u) | 1u) {
    next();
    state += seed;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = state;
    state = old * 6364136223846793005ULL + inc;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  float uniform() { return static_cast<float>(next() >> 8) * 0x1p-24f; }
};

SampledWavelengths at_550nm() { return SampledWavelengths::from_samples({550, 550, 550, 550}, {1, 1, 1, 1}); }

}  // namespace

MinimalPathTracer::MinimalPathTracer(const CornellBox& box) : box_(box) {
  const Scene& scene = *box.scene;
  const std::size_t n = scene.geometry().shape_count();
  albedo_.assign(n, 0.0f);
  int emitters = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const ShapeBinding& b = scene.binding(i);
    if (b.lambert) albedo_[i] = b.lambert->reflectance(at_550nm())[0];
    if (!b.emitter) continue;
    ++emitters;
    const auto* r = std::get_if<Rectangle>(&scene.geometry().shape(i));
    if (!r) throw std::invalid_argument("minimal path tracer: the emitter is not a rectangle");
    emitter_ = i;
    corner_ = r->corner, edge1_ = r->edge1, edge2_ = r->edge2, light_normal_ = r->normal();
    area_ = static_cast<float>(r->area());
    radiance_ = b.emitter->radiance(light_normal_, light_normal_, at_550nm())[0];
  }
  if (emitters != 1) throw std::invalid_argument("minimal path tracer: expected exactly one emitter");
}

MinimalRun MinimalPathTracer::render(int max_depth, std::uint64_t seed, std::vector<RecordedRay>* record) const {
  const RTCScene scene = box_.scene->geometry().embree_scene();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  constexpr float kEps = 1e-4f, kInvPi = std::numbers::inv_pi_v<float>;
  MinimalRun run;
  const int w = box_.camera.width(), h = box_.camera.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Pcg32 rng(seed, static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(w) + static_cast<std::uint64_t>(x));
      const float jx = rng.uniform(), jy = rng.uniform();
      const CameraRay cr = box_.camera.generate_ray({static_cast<float>(x) + jx, static_cast<float>(y) + jy});
      glm::vec3 o = cr.origin, d = cr.direction;
      float beta = 1.0f, L = 0.0f;
      for (int depth = 0;; ++depth) {
        RTCRayHit rh;
        rh.ray.org_x = o.x, rh.ray.org_y = o.y, rh.ray.org_z = o.z;
        rh.ray.dir_x = d.x, rh.ray.dir_y = d.y, rh.ray.dir_z = d.z;
        rh.ray.tnear = 0.0f, rh.ray.tfar = std::numeric_limits<float>::infinity(), rh.ray.time = 0.0f;
        rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        if (record) record->push_back({Ray{o, d, 0.0f, std::numeric_limits<float>::infinity()},
                                       depth == 0 ? RayKind::camera : RayKind::bounce});
        ++(depth == 0 ? run.rays.camera : run.rays.bounce);
        rtcIntersect1(scene, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
        const std::uint32_t g = rh.hit.geomID;
        if (g == emitter_ && depth == 0) L += beta * radiance_;
        const float albedo = albedo_[g];
        if (depth >= max_depth || albedo == 0.0f) break;
        glm::vec3 n = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
        if (glm::dot(n, d) > 0.0f) n = -n;
        const glm::vec3 p = o + rh.ray.tfar * d + kEps * n;
        // Next-event estimation: a point on the light by area.
        const glm::vec3 q = corner_ + rng.uniform() * edge1_ + rng.uniform() * edge2_;
        glm::vec3 wi = q - p;
        const float dist2 = glm::dot(wi, wi), dist = std::sqrt(dist2);
        wi /= dist;
        const float cos_p = glm::dot(n, wi), cos_l = std::abs(glm::dot(light_normal_, wi));
        if (cos_p > 0.0f && cos_l > 0.0f) {
          RTCRay s;
          s.org_x = p.x, s.org_y = p.y, s.org_z = p.z;
          s.dir_x = wi.x, s.dir_y = wi.y, s.dir_z = wi.z;
          s.tnear = 0.0f, s.tfar = dist * (1.0f - 1e-3f), s.time = 0.0f;
          s.mask = 0xFFFFFFFFu, s.id = 0, s.flags = 0;
          if (record) record->push_back({Ray{p, wi, 0.0f, s.tfar}, RayKind::shadow});
          ++run.rays.shadow;
          rtcOccluded1(scene, &context, &s);
          if (s.tfar >= 0.0f) L += beta * albedo * kInvPi * radiance_ * cos_p * cos_l * area_ / dist2;
        }
        // A cosine-weighted direction, with the project's own sampling and frame (the Lambert BSDF's).
        const float u1 = rng.uniform(), u2 = rng.uniform();
        const glm::vec3 local = sample_cosine_hemisphere({u1, u2});
        glm::vec3 t, bt;
        orthonormal_basis(n, t, bt);
        d = glm::normalize(local.x * t + local.y * bt + local.z * n);
        o = p;
        beta *= albedo;  // f cos / pdf = albedo
        if (depth + 1 >= 3 && beta < 1.0f) {
          if (!(rng.uniform() < beta)) break;
          beta = 1.0f;
        }
      }
      run.sum += L;
    }
  return run;
}

}  // namespace candela::bench
