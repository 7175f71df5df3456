#pragma once
// Cook-Torrance microfacet reflection: a rough specular interface (GGX or
// Beckmann normals, Smith height-correlated masking-shadowing, exact Fresnel
// of a dielectric index or of a conductor's complex index) over an optional
// Lambertian base kd:
//
//   f(wo, wi) = D(h) G2(wo, wi) F(wo.h) / (4 |cos wo| |cos wi|)
//             + kd / pi (1 - F(|cos wo|)) (1 - F(|cos wi|))
//
// with h the half vector. Energy split: the base only receives the light the
// interface transmits and only emits what it lets out, at the macro-surface
// angles (the Fresnel-weighted diffuse of Shirley et al. 1997, "A
// Practitioners' Assessment of Light Reflection Models", with the exact F in
// place of Schlick's approximation and without their normalisation). The sum
// is reciprocal; its directional albedo is not bounded by construction (this
// is no energy-conserving layering: inter-reflections under the interface are
// ignored), but the tests measure it <= 1 with kd = 1 over the whole roughness
// / angle grid for indices 1.5 and 2.4, BK7 and copper (largest 0.92).
//
// Reflection only, on both sides (wo.z < 0 mirrors the frame). Sampling: the
// specular lobe with probability p (F(|cos wo|) against the base's share
// kd (1 - F), at the hero wavelength, clamped to [0.1, 0.9] when kd is not
// black; 1 otherwise), through the distribution's normal sampling, else the
// cosine-weighted hemisphere; the pdf is the exact mixture. A dispersive index changes only F
// per wavelength (reflected directions do not depend on it): every wavelength
// is kept.

#include <variant>

#include "materials/bsdf.h"
#include "materials/index_of_refraction.h"
#include "materials/microfacet_distribution.h"
#include "spectral/spectrum.h"

namespace candela {

class CookTorrance final : public Bsdf {
 public:
  // alpha in (0, 1] (see microfacet_distribution.h); kd within [0, 1]; the
  // index of the specular layer relative to the outside. Throws
  // std::invalid_argument naming "cook-torrance" and the parameter.
  CookTorrance(MicrofacetType type, float alpha, IndexOfRefraction ior, Spectrum kd = Spectrum());
  CookTorrance(MicrofacetType type, float alpha, ComplexIor metal, Spectrum kd = Spectrum());

  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  std::string describe() const override;

  const MicrofacetDistribution& distribution() const { return distribution_; }

 private:
  // The indices at the wavelengths of one query, looked up once.
  struct Indices {
    SampledSpectrum eta, k;
    bool conductor = false;
    SampledSpectrum fresnel(float c) const;  // reflectance at the (unsigned) cosine c
  };
  Indices indices(const SampledWavelengths& lambda) const;
  // In the frame where wo.z > 0.
  SampledSpectrum eval_upper(const glm::vec3& wo, const glm::vec3& wi, const Indices& n,
                             const SampledWavelengths& lambda) const;
  float pdf_upper(const glm::vec3& wo, const glm::vec3& wi, float p_specular) const;
  float specular_probability(const glm::vec3& wo, const SampledWavelengths& lambda) const;

  MicrofacetDistribution distribution_;
  std::variant<IndexOfRefraction, ComplexIor> fresnel_;
  Spectrum kd_;
  bool has_kd_ = false;
};

}  // namespace candela
