#pragma once
// A smooth dielectric interface (glass, water): specular reflection and
// refraction, weighted by the exact unpolarised Fresnel reflectance F.
//
// Sides: the medium with the index ior lies on the side OPPOSITE the normal
// ("inside"); the normal points outside (index 1). wo.z > 0: the ray comes
// from outside; wo.z < 0: from inside (where total internal reflection can
// happen).
//
// sample() picks reflection with probability F and refraction with 1 - F, so
// the weights are 1 (reflection) and 1 / eta'^2 (refraction), with eta' the
// index of wi's side over wo's side: radiance is scaled by 1 / eta'^2 across
// the boundary (pbrt-v4 section 9.5.2, TransportMode::Radiance; Veach 1997,
// section 5.2). sample_importance() is the same without that factor (the
// adjoint, for photons / light tracing), weights 1 for both branches. Both
// lobes are deltas, so eval_importance() and pdf_importance() are 0 (Bsdf's
// defaults), as eval() and pdf() are.
//
// Dispersion: if the index varies with wavelength, the refracted direction
// depends on it, so both samplers terminate the secondary wavelengths
// (lambda.terminate_secondary()), use the hero wavelength's index for the
// Fresnel choice and the direction, and set BsdfSample::wavelength_dependent.
// A non-dispersive interface keeps every wavelength.

#include "materials/bsdf.h"
#include "materials/index_of_refraction.h"

namespace candela {

class Dielectric final : public Bsdf {
 public:
  explicit Dielectric(IndexOfRefraction ior);

  SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override {
    return SampledSpectrum(0.0f);
  }
  float pdf(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return 0.0f; }
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample_importance(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                              SampledWavelengths& lambda) const override;
  bool is_specular() const override { return true; }
  std::string describe() const override;

  const IndexOfRefraction& ior() const { return ior_; }
  bool is_dispersive() const override { return ior_.dispersive(); }

 private:
  std::optional<BsdfSample> sample_mode(const glm::vec3& wo, float u_lobe, SampledWavelengths& lambda,
                                        bool radiance) const;

  IndexOfRefraction ior_;
};

}  // namespace candela
