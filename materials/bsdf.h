#pragma once
// The interface every reflection model implements. Directions are unit
// vectors in the local shading frame (z = shading normal), both pointing away
// from the surface: wo toward the viewer (or where the light goes), wi toward
// where the light comes from. Shared by the path tracer (which samples wi
// from wo) and, through the importance-mode queries below (eval_importance,
// pdf_importance, sample_importance), by particle tracers (photon mapping,
// light tracing), for which wo is where the particle came from and wi where it
// goes.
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
  // Importance mode: the same three queries for a particle (a photon, a light
  // tracer's subpath) that carries power from the lights instead of radiance
  // toward the camera. Path, light and photon tracers share them, so adjoint
  // transport is handled here once. Convention, both vectors unit, local,
  // pointing away from the surface:
  //   wo  the direction the particle ARRIVED FROM (toward the previous vertex,
  //       i.e. toward the light side of the path);
  //   wi  the direction it LEAVES IN (toward the next vertex, the camera side).
  // eval_importance(wo, wi) is the adjoint BSDF f*(wo, wi) = f(wi, wo): the
  // light flows from wo to wi, which in radiance terms is eval with the
  // arguments swapped (Veach 1997, "Robust Monte Carlo methods for light
  // transport simulation", ch. 3 and section 5.2). pdf_importance(wo, wi) is
  // the solid-angle density with which sample_importance(wo, ...) returns wi.
  // sample_importance's BsdfSample has f = f*(wo, wi) and pdf = that density
  // (for a non-delta lobe: f = eval_importance(wo, wi) and pdf =
  // pdf_importance(wo, wi) up to float rounding), so its weight() =
  // f* |cos(wi)| / pdf multiplies the particle's power. Its eta is still the
  // relative index of the refraction (for the caller's bookkeeping), but the
  // weight carries no 1 / eta'^2 (see Dielectric).
  //
  // The shading-normal correction of Veach's section 5.3 is not part of these
  // (they live in the shading frame and cannot see the geometric normal): see
  // materials/adjoint_transport.h, which a particle tracer calls instead of
  // weight().
  //
  // Defaults: eval_importance swaps the arguments of eval, which is right for
  // every model by the definition of the adjoint (a reciprocal model returns
  // eval(wo, wi) up to rounding, a non-reciprocal one its true adjoint), so
  // no model needs to override it. sample_importance defaults to sample() and
  // pdf_importance to pdf(): right when a model samples particles with the
  // same density as camera paths. A model whose sample_importance draws wi
  // differently must override pdf_importance too.
  virtual SampledSpectrum eval_importance(const glm::vec3& wo, const glm::vec3& wi,
                                          const SampledWavelengths& lambda) const {
    return eval(wi, wo, lambda);
  }
  virtual float pdf_importance(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const {
    return pdf(wo, wi, lambda);
  }
  // u_lobe and u as for sample(). A reciprocal model needs nothing else, so
  // this defaults to sample(); a refractive interface overrides it, because
  // radiance is scaled by 1/eta^2 across the boundary and importance is not
  // (Veach 1997, section 5.2), and a non-reciprocal model because its f*
  // differs from f (DiffuseGlossyMixture).
  virtual std::optional<BsdfSample> sample_importance(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                                      SampledWavelengths& lambda) const {
    return sample(wo, u_lobe, u, lambda);
  }
  // True if every lobe is a delta (no use in light sampling at this vertex).
  virtual bool is_specular() const { return false; }
  // True if sampling may depend on the hero wavelength (dispersion).
  virtual bool is_dispersive() const { return false; }
  // False if sample() ignores u_lobe (a BSDF of one lobe): a caller may then skip drawing it (SampleStream::skip_1d).
  virtual bool uses_lobe_sample() const { return true; }
  virtual std::string describe() const = 0;
};

inline float cos_theta(const glm::vec3& w) { return w.z; }
inline float abs_cos_theta(const glm::vec3& w) { return w.z < 0.0f ? -w.z : w.z; }
inline bool same_hemisphere(const glm::vec3& a, const glm::vec3& b) { return a.z * b.z > 0.0f; }

inline SampledSpectrum BsdfSample::weight() const {
  return pdf > 0.0f ? f * (abs_cos_theta(wi) / pdf) : SampledSpectrum(0.0f);
}

}  // namespace candela
