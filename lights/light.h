#pragma once
// The interface every light implements, shared by the path tracer (next-event
// estimation: sample_li / pdf_li), by BSDF-sampled paths that hit an emitter
// (emitted radiance and pdf_li for MIS), by probes, and by the photon mapper
// (emission sampling: sample_le with its position and direction pdfs).
//
// Every spectrum a light returns is absolute: radiance in W m^-2 sr^-1 nm^-1
// (or, for a delta light, the radiance-equivalent of its intensity / d^2).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "photometry/units.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

// The receiving point of next-event estimation.
struct LightSampleContext {
  glm::vec3 p{0.0f};
  glm::vec3 n{0.0f};  // surface (or probe) normal; zero when there is none
};

// A direction toward a light with the radiance arriving along it.
struct LightLiSample {
  SampledSpectrum radiance;   // L arriving at p from wi (delta lights: I / d^2)
  glm::vec3 wi{0.0f};         // unit, from p toward the light
  glm::vec3 p_light{0.0f};    // the point sampled on the light (for the shadow ray)
  float distance = 0.0f;      // |p_light - p|; infinity for lights at infinity
  float pdf = 0.0f;           // solid-angle pdf of wi (delta lights: 1)
  bool delta = false;         // a point or directional light: no MIS with BSDF sampling
};

// A ray leaving a light, for photon emission.
//
// flux_weight() is the spectral radiant power, W nm^-1 at each sampled
// wavelength, that this one photon carries: L cos / (pdf_position
// pdf_direction), where for a punctual light L is its intensity (W sr^-1
// nm^-1) and the position density is a delta of weight 1. Its expectation over
// the light's samples is the light's spectral radiant flux Phi(lambda), so N
// photons each carrying flux_weight() / N (divided also by the probability of
// choosing the light, and by the wavelength pdf to integrate over lambda)
// distribute the light's radiant_power().
struct LightLeSample {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f};
  glm::vec3 normal{0.0f};     // of the emitting surface at origin; zero for punctual lights
  SampledSpectrum radiance;   // emitted radiance (punctual lights: intensity) along direction
  float pdf_position = 0.0f;  // area density of origin (1 for a punctual light)
  float pdf_direction = 0.0f; // solid-angle density of direction
  // |cos| between normal and direction: the projection of the emitting area
  // onto the ray. 1 for punctual lights, and for lights at infinity whose
  // emission disk faces the sampled direction.
  float cos_emission = 1.0f;

  // W nm^-1 per sampled wavelength; zero unless both pdfs are positive.
  SampledSpectrum flux_weight() const {
    if (!(pdf_position > 0.0f) || !(pdf_direction > 0.0f)) return SampledSpectrum(0.0f);
    return radiance * (cos_emission / (pdf_position * pdf_direction));
  }
};

// Where a light at a finite distance is and how strongly it can shine: every emitting point lies within radius of
// centre, and no direction gets more than peak_intensity (W/sr over the transported range). The spatial light
// sampler weighs the light by peak_intensity / distance^2 from a shading point.
struct LightBounds {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  double peak_intensity = 0.0;
};

class Light {
 public:
  virtual ~Light() = default;

  virtual std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                                 const SampledWavelengths& lambda) const = 0;
  virtual std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                                 const SampledWavelengths& lambda) const = 0;

  // Radiant power over the transported range, W: the weight of power-proportional light selection.
  virtual double radiant_power() const = 0;
  // Luminous flux from the definition, lm (reported by `candela info`).
  virtual LuminousFlux luminous_flux() const = 0;
  // The spectral shape of the emission, at any scale: every light here emits
  // one spectrum times a factor of position and direction, so this times
  // radiant_power() / (its integral over the range) is the spectral radiant
  // power. The scene's adaptive wavelength distribution is built from it.
  virtual Spectrum emission_spectrum() const = 0;

  virtual bool is_delta() const = 0;
  virtual std::string describe() const = 0;

  // For the spatial light sampler (light_sampler.h). A light at a finite distance gives its bounds; a light at
  // infinity (environment, sun, sky) gives none and instead the most irradiance it gives any point,
  // W m^-2 over the transported range (irradiance_bound).
  virtual std::optional<LightBounds> bounds() const { return std::nullopt; }
  virtual double irradiance_bound() const { return 0.0; }
};

}  // namespace candela
