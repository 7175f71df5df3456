#pragma once
// A perfect specular reflector with a spectral reflectance: wi is wo mirrored
// about the normal, and the path throughput is multiplied by the reflectance.

#include "materials/bsdf.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectrum.h"

namespace candela {

class Mirror final : public Bsdf {
 public:
  explicit Mirror(Spectrum reflectance);
  SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override {
    return SampledSpectrum(0.0f);
  }
  float pdf(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return 0.0f; }
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  bool is_specular() const override { return true; }
  bool uses_lobe_sample() const override { return false; }
  std::string describe() const override;

 private:
  DenseSpectrum reflectance_;  // baked for sampling; reflectance_.spectrum() is the exact one
};

}  // namespace candela
