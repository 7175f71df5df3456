#pragma once
// Next-event estimation at a surface point: one light chosen by the scene's
// light sampler, one point (or direction) sampled on it, one shadow ray. Shared
// by the path tracer (weighted by MIS against BSDF sampling, whose emitter hits
// it also counts) and by the photon integrator's direct term (weight 1: there,
// BSDF-sampled rays that hit an emitter add nothing, so nothing is counted twice).
//
// The estimate is f(wo, wi) |cos(wi)| L_i w / (P(light) pdf(wi)), in the radiance
// units of the lights (W m^-2 sr^-1 nm^-1 per unit throughput).

#include <cmath>
#include <cstddef>
#include <optional>

#include <glm/geometric.hpp>

#include "geometry/frame.h"
#include "geometry/surface_hit.h"
#include "integrators/ray_counts.h"
#include "integrators/sample_stream.h"
#include "materials/bsdf.h"
#include "scenes/scene.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

enum class DirectLightWeighting {
  mis,     // power heuristic against BSDF sampling of the same direction
  unit,    // weight 1: the caller never counts emitters found by BSDF sampling
};

// What may be known, without a ray, of whether light number light_index (its
// index in Scene::lights()) is visible from a surface point p with front
// normal n: true, false, or nothing (then the shadow ray is cast). The photon
// integrator's shadow photons give such hints (an approximation: see
// integrators/shadow_photon_hint.h).
class VisibilityHint {
 public:
  virtual ~VisibilityHint() = default;
  virtual std::optional<bool> visible(const glm::vec3& p, const glm::vec3& n, std::size_t light_index) const = 0;
};

struct ShadingPoint {
  const SurfaceHit* hit = nullptr;
  const Bsdf* bsdf = nullptr;
  Frame frame;             // shading frame (z = shading normal)
  glm::vec3 wo{0.0f};      // local, toward the viewer
};

// The shading frame at a hit (unit shading normal and tangent taken as they
// are; anything else repaired by Frame::from_shading). Inline: returned through memory, the frame's float
// stores were read back as wider loads before they retired, a stall at every vertex.
inline Frame shading_frame(const SurfaceHit& hit) {
  const glm::vec3& n = hit.shading_normal;
  const glm::vec3& t = hit.tangent;
  constexpr float kTolerance = 1e-6f;  // a few float ulps of 1
  const float nn = glm::dot(n, n), tt = glm::dot(t, t), nt = glm::dot(n, t);
  if (std::abs(nn - 1.0f) <= kTolerance && std::abs(tt - 1.0f) <= kTolerance && std::abs(nt) <= kTolerance)
    return Frame{t, glm::cross(n, t), n};
  return Frame::from_shading(n, hit.geometric_normal, t);
}

// Draws two sample sets from stream, in this order: the light choice (1-D) and
// the point on the light (2-D), whether or not the light contributes, so the
// stream's later dimensions do not depend on the outcome. Counts (and shows the observer) the shadow ray when one is cast;
// with a hint that knows the answer, no ray is cast (counts.shadow_skipped).
SampledSpectrum estimate_direct_light(const Scene& scene, const ShadingPoint& point, const SampledWavelengths& lambda,
                                      SampleStream& stream, DirectLightWeighting weighting, RayCounts& counts,
                                      RayObserver* observer = nullptr, const VisibilityHint* hint = nullptr);

// Power heuristic with exponent 2 (Veach 1997) for two strategies.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.0f ? a / (a + b) : 0.0f;
}

}  // namespace candela
