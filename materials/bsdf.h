#pragma once
// The interface every reflection model implements. Directions are unit
// vectors in the local shading frame (z = shading normal), both pointing away
// from the surface: wo toward the viewer (or where the light goes), wi toward
// where the light comes from. Shared by the path tracer (which samples wi
// from wo) and the photon mapper (which samples the outgoing direction of a
// photon from its incoming one: every reciprocal model can be used both ways).
//
// Materials reflect on both sides of a surface: an implementation handles
// wo.z < 0 by mirroring the frame (see two_sided() helpers below).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

struct BsdfSample {
  glm::vec3 wi{0.0f};
  SampledSpectrum f;        // BSDF value (for a delta lobe: the weight times pdf / |cos|, see below)
  float pdf = 0.0f;         // solid-angle pdf of wi; for a delta lobe, the discrete probability of the lobe
  bool delta = false;       // a Dirac lobe (mirror, smooth dielectric): f and pdf are "per delta"
  bool wavelength_dependent = false;  // wi depends on the hero wavelength (dispersion)
  // For a refraction, the relative index eta' of wi's side over wo's side (the radiance weight carries 1 / eta'^2);
  // 1 otherwise. Russian roulette takes it out of the throughput (PathTracer).
  float eta = 1.0f;
  // The Monte Carlo weight f |cos(wi)| / pdf, the factor a path's throughput gets.
  SampledSpectrum weight() const;
};

class Bsdf {
 public:
  virtual ~Bsdf() = default;
  // f(wo, wi); zero for delta lobes.
  virtual SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const = 0;
  // Solid-angle density with which sample() returns wi; zero for delta lobes.
  virtual float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const = 0;
  // u_lobe picks a lobe (or absorption, returning nullopt), u picks a direction.
  // The lambda is non-const so that a dispersive model can terminate the secondary wavelengths.
  virtual std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                           SampledWavelengths& lambda) const = 0;
  // The same for a particle carrying importance (photons, light tracing): wo is the
  // direction the particle arrived from, wi the sampled direction it leaves in, and
  // the weight multiplies its power. Reciprocal models need nothing else, so this
  // defaults to sample(); a refractive interface overrides it, because radiance is
  // scaled by 1/eta^2 across the boundary and importance is not (Veach 1997, ch. 5;
  // pbrt-v4 section 9.5.2, "Non-Symmetric Scattering and Refraction").
  virtual std::optional<BsdfSample> sample_importance(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                                      SampledWavelengths& lambda) const {
    return sample(wo, u_lobe, u, lambda);
  }
  // True if every lobe is a delta (no use in light sampling at this vertex).
  virtual bool is_specular() const { return false; }
  // True if sampling may depend on the hero wavelength (dispersion).
  virtual bool is_dispersive() const { return false; }
  virtual std::string describe() const = 0;
};

inline float cos_theta(const glm::vec3& w) { return w.z; }
inline float abs_cos_theta(const glm::vec3& w) { return w.z < 0.0f ? -w.z : w.z; }
inline bool same_hemisphere(const glm::vec3& a, const glm::vec3& b) { return a.z * b.z > 0.0f; }

inline SampledSpectrum BsdfSample::weight() const {
  return pdf > 0.0f ? f * (abs_cos_theta(wi) / pdf) : SampledSpectrum(0.0f);
}

}  // namespace candela
