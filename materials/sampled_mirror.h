#pragma once
// A perfect specular reflector whose reflectance is known only at the
// wavelengths of one path vertex (a texture lookup at a hit,
// textures/textured_material.h); otherwise the same as Mirror.

#include "materials/bsdf.h"

namespace candela {

class SampledMirror final : public Bsdf {
 public:
  explicit SampledMirror(const SampledSpectrum& reflectance) : reflectance_(reflectance) {}
  SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override {
    return SampledSpectrum(0.0f);
  }
  float pdf(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return 0.0f; }
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  bool is_specular() const override { return true; }
  bool uses_lobe_sample() const override { return false; }
  std::string describe() const override { return "mirror (textured)"; }

 private:
  SampledSpectrum reflectance_;
};

}  // namespace candela
