#pragma once
// A uniform environment: radiance L(lambda) arriving from every direction at
// infinity. A horizontal unoccluded plane under it receives E = pi L.

#include "lights/infinite_light.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectrum.h"

namespace candela {

class UniformEnvironment final : public InfiniteLight {
 public:
  // scene_centre and scene_radius bound the scene (for emission sampling and power).
  UniformEnvironment(Spectrum radiance, glm::vec3 scene_centre, float scene_radius);

  // With a normal in ctx, cosine-weighted about it (exact importance sampling
  // of the irradiance integral); without, uniform over the sphere.
  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  // The solid-angle pdf sample_li has for direction wi.
  float pdf_li(const LightSampleContext& ctx, const glm::vec3& wi) const override;
  // The same radiance L(lambda) from every direction wi.
  SampledSpectrum radiance(const glm::vec3& wi, const SampledWavelengths& lambda) const override;

  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  double irradiance_bound() const override;  // pi L: a hemisphere of it
  Spectrum emission_spectrum() const override { return radiance_.spectrum(); }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return false; }
  std::string describe() const override;

 private:
  DenseSpectrum radiance_;  // baked for sampling; radiance_.spectrum() is the exact one
  glm::vec3 centre_;
  float radius_;
};

}  // namespace candela
