#pragma once
// A light at infinity (a uniform environment, a sky, a sun with an angular
// diameter): radiance arrives from directions, not from points, so a ray that
// escapes the scene "hits" every infinite light at once. The path tracer adds radiance(d) of each one to an
// escaped ray of direction d, weighted by MIS against next-event estimation
// with that light's selection probability times pdf_li.
//
// Several may be present together (e.g. a sky plus a uniform environment):
// their radiances add up.

#include <glm/vec3.hpp>

#include "lights/light.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

class InfiniteLight : public Light {
 public:
  // Spectral radiance, W m^-2 sr^-1 nm^-1, arriving at any point of the scene
  // from unit direction wi (pointing away from the scene, toward the light:
  // the direction of an escaped ray).
  virtual SampledSpectrum radiance(const glm::vec3& wi, const SampledWavelengths& lambda) const = 0;
  // The density, with respect to solid angle (sr^-1), with which
  // sample_li(ctx, ...) returns the unit direction wi; 0 where it never does.
  virtual float pdf_li(const LightSampleContext& ctx, const glm::vec3& wi) const = 0;
};

}  // namespace candela
