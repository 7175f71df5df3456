#pragma once
// The honesty check of the path tracer's probes: finds light it cannot sample.
//
// Next-event estimation connects a shading point straight to a light, and BSDF
// sampling only meets a light whose emission it can hit. A delta light (point,
// spot, goniometric, or directional without angular diameter: Light::is_delta)
// cannot be hit, so every path light -> specular surface(s) -> receiver has no
// sampling strategy at all: a probe under a point light above a mirror reads
// the direct light only, with an error bar that says nothing of the rest.
//
// The check traces particles from the delta lights (Light::sample_le), lets
// them bounce off the specular (delta) lobes only (Bsdf::sample_importance), and
// looks where the ones that made at least one specular bounce go:
//  * illuminance probe point (and every grid point): a path segment passes
//    within `radius` of the point, travelling toward its front side
//    (dot(direction, normal) < 0), and does not stop in front of the point's
//    plane (a surface just in front of the probe shields it);
//  * luminance probe: a segment passes within `radius` of the probe point,
//    arriving from inside its viewing cone widened by the angle `radius`
//    subtends from the segment's start, not stopping before the plane through
//    the probe point across its direction; or the particle lands on a
//    non-specular surface inside the cone (widened by `radius`), on the side
//    the probe is, with nothing in between: the probe may then see that
//    caustic (only surfaces seen directly; a caustic seen through a mirror is
//    not looked for);
//  * anywhere: a landing on a non-specular surface is a caustic an image
//    misses, and what that surface reflects may be missing from the probes'
//    indirect light too (image_warnings).
// Particles are only evidence of reach: their power is not estimated, so
// even a faint glint (a 4 % Fresnel reflection) warns.
//
// Cost: the particles are split evenly over the delta lights, in blocks run in
// parallel and merged in order, so the report depends on the seed only, not on
// the thread count. On the tests' scenes (unsampled_light_check_test.cpp: two
// to four rectangles, 65536 particles, a few probes) it takes 8-16 ms on one
// core (taskset -c 0; 20-30 ms with two threads while another process kept
// the second core busy); a scene without a delta light or without a specular
// surface (Scene::has_specular) returns at once without tracing.

#include <cstdint>
#include <string>
#include <vector>

#include "scenes/probe_description.h"
#include "scenes/scene.h"

namespace candela {

struct UnsampledLightCheckSettings {
  std::uint64_t photons = 65536;  // over all delta lights, split evenly
  int max_specular_bounces = 8;
  // Metres; <= 0: 2 % of the largest extent of the shapes' bounding box.
  float radius = 0.0f;
  std::uint64_t seed = 0;
};

struct UnsampledLightReport {
  // Per probe, in the order given: the warnings for it (one per delta light
  // that reaches it), empty when there is nothing to say.
  std::vector<std::vector<std::string>> probe_warnings;
  // Per probe: the indices of its points reached (a grid's row-major along
  // edge1 then edge2, as ProbeResult::points; {0} for a single point).
  // A grid gets one warning per light, with the count of its points reached.
  std::vector<std::vector<std::size_t>> probe_points_reached;
  // Per probe: how many particles (over all lights) reached it in one of the
  // ways above.
  std::vector<std::uint64_t> probe_photons;
  // For an image: light the path tracer cannot sample lands on surfaces of the
  // scene at all (one warning per delta light).
  std::vector<std::string> image_warnings;
  std::uint64_t photons_traced = 0;  // how much evidence the check looked at
  std::uint64_t photons_landed = 0;  // of which landed on a non-specular surface after a specular bounce
  float radius = 0.0f;               // the radius used, metres
};

UnsampledLightReport check_unsampled_light(const Scene& scene, const std::vector<ProbeDescription>& probes,
                                           const UnsampledLightCheckSettings& settings = {});

}  // namespace candela
