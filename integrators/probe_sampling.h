#pragma once
// The rays every integrator's probes share: the cone of a luminance probe and
// the direct light at an illuminance probe by next-event estimation to every
// light (each sampled once, weight 1: used where nothing else counts direct
// light; the path tracer's probes add MIS with their hemisphere ray instead).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/ray.h"
#include "integrators/sample_stream.h"
#include "scenes/scene.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

// A ray from p (moved along the axis by position_error, so a probe on a surface looking away from it does not see
// it) in a direction uniform over the cone of half-angle aperture (radians, <= pi/2) around the unit axis, from u.
Ray probe_cone_ray(const glm::vec3& p, const glm::vec3& axis, float aperture, float position_error, const glm::vec2& u);

// Irradiance at p on a plane of unit normal n from every light, unoccluded, W m^-2 nm^-1 at lambda: one sample of
// each light (two uniforms from stream per light).
SampledSpectrum probe_direct_irradiance(const Scene& scene, const glm::vec3& p, const glm::vec3& n,
                                        float position_error, const SampledWavelengths& lambda, SampleStream& stream);

}  // namespace candela
