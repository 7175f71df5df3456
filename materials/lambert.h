#pragma once
// Lambertian (ideal diffuse) reflection: f = rho / pi, with rho the
// directional-hemispherical reflectance (albedo) as a spectrum in [0, 1].
// Cosine-weighted sampling, so the sample weight is exactly rho.

#include "materials/bsdf.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectrum.h"

namespace candela {

class Lambert final : public Bsdf {
 public:
  // Throws std::invalid_argument if the reflectance exceeds 1 or is negative anywhere it is sampled.
  explicit Lambert(Spectrum reflectance);
  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  std::string describe() const override;
  bool uses_lobe_sample() const override { return false; }
  // The reflectance at the wavelengths lambda: the values eval (times 1/pi) and sample use.
  SampledSpectrum reflectance(const SampledWavelengths& lambda) const { return reflectance_.sample(lambda); }

 private:
  DenseSpectrum reflectance_;  // baked for sampling; reflectance_.spectrum() is the exact one
};

}  // namespace candela
