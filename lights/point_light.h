#pragma once
// An isotropic point light of spectral intensity I(lambda), W sr^-1 nm^-1.
// Its luminous intensity is K_m integral V I d lambda (cd) and its flux 4 pi
// times that (lm).

#include "lights/light.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectrum.h"

namespace candela {

class PointLight final : public Light {
 public:
  PointLight(glm::vec3 position, Spectrum intensity);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  std::optional<LightBounds> bounds() const override;  // isotropic: the power over 4 pi
  Spectrum emission_spectrum() const override { return intensity_.spectrum(); }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return true; }
  std::string describe() const override;

  const glm::vec3& position() const { return position_; }

 private:
  glm::vec3 position_;
  DenseSpectrum intensity_;  // baked for sampling; intensity_.spectrum() is the exact one
};

}  // namespace candela
