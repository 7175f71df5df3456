#pragma once
// A Lambertian reflector whose reflectance is known only at the wavelengths
// of one path vertex: f = rho / pi with rho given as a SampledSpectrum (a
// texture lookup at a hit, textures/textured_material.h). Valid only for the
// SampledWavelengths it was made for; otherwise the same as Lambert
// (cosine-weighted sampling, weight exactly rho, both sides).

#include "materials/bsdf.h"

namespace candela {

class SampledLambert final : public Bsdf {
 public:
  explicit SampledLambert(const SampledSpectrum& reflectance) : reflectance_(reflectance) {}
  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  std::string describe() const override;
  bool uses_lobe_sample() const override { return false; }
  const SampledSpectrum& reflectance() const { return reflectance_; }

 private:
  SampledSpectrum reflectance_;
};

}  // namespace candela
