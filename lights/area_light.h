#pragma once
// A diffuse emitter attached to a shape of the geometry scene: uniform
// spectral radiance L(lambda) leaving the side the shape's normal points to
// (or both sides). Sampled by solid angle from the receiving point where the
// shape allows it (spheres) and by area otherwise, with exact pdfs.

#include "geometry/geometry_scene.h"
#include "lights/light.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectrum.h"

namespace candela {

class AreaLight final : public Light {
 public:
  // geometry must outlive the light (the prepared Scene owns both).
  AreaLight(const GeometryScene* geometry, std::uint32_t shape_index, Spectrum radiance, bool two_sided);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  // The solid-angle pdf of sample_li for the point p_light (normal n_light) seen from ctx.
  float pdf_li(const LightSampleContext& ctx, const glm::vec3& p_light, const glm::vec3& n_light) const;
  // Radiance leaving point with normal n toward direction w (unit, away from the surface).
  SampledSpectrum radiance(const glm::vec3& n, const glm::vec3& w, const SampledWavelengths& lambda) const;

  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  Spectrum emission_spectrum() const override { return radiance_.spectrum(); }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return false; }
  std::string describe() const override;
  std::uint32_t shape_index() const { return shape_index_; }

 private:
  const GeometryScene* geometry_;
  std::uint32_t shape_index_;
  DenseSpectrum radiance_;  // baked for sampling; radiance_.spectrum() is the exact one
  bool two_sided_;
};

}  // namespace candela
