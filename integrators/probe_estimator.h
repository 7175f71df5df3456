#pragma once
// One-sample estimators of what probes measure, in photometric units:
//
//  * illuminance (lx) at a point with a normal, E = integral of L cos over the
//    hemisphere: next-event estimation to EVERY light plus one cosine-weighted
//    hemisphere ray (which brings indirect light, traced with the path tracer),
//    the direct part of both strategies combined by MIS (power heuristic);
//  * luminance (cd/m^2): the mean radiance arriving at a point from within a
//    cone of directions (uniform in solid angle), converted with V and K_m.
//
// A probe point exactly on a surface measures the light arriving at that
// surface: its rays start from the point moved off the surface along the
// normal by a bound of float rounding error (geometry/ray_offset.h), 1e-6 of
// the larger of the point's and the scene's largest coordinate (a surface's
// rounding follows the coordinates that define it, not the point's), so the
// surface neither shadows nor occludes the probe. A luminance probe's rays
// start from the point moved by that bound along its viewing axis: one on a
// surface looking away from it along (or within ~40 degrees of) the normal
// does not see the surface; at grazing views, place it off the surface.

#include <glm/vec3.hpp>

#include "integrators/path_tracer.h"
#include "integrators/sample_stream.h"
#include "scenes/scene.h"

namespace candela {

// The offset that moves a probe point off a surface it lies on: a bound of the
// rounding error of a surface point at p in a scene of the given coordinate
// magnitude (Scene::coordinate_magnitude), metres.
float probe_position_error(const glm::vec3& p, float scene_magnitude);

struct ProbeValue {
  double photopic = 0.0;  // lx or cd/m^2
  double scotopic = 0.0;  // the same with V'(lambda) and K'_m
};

class ProbeEstimator {
 public:
  // Wavelengths are drawn from scene.wavelengths().
  ProbeEstimator(const Scene& scene, PathTracerSettings settings);

  ProbeValue illuminance(const glm::vec3& p, const glm::vec3& n, SampleStream& stream) const;
  ProbeValue luminance(const glm::vec3& p, const glm::vec3& direction, float aperture_rad, SampleStream& stream) const;

 private:
  const Scene& scene_;
  PathTracer tracer_;
};

}  // namespace candela
