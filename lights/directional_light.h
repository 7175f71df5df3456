#pragma once
// A directional light (a sun): light arriving from infinitely far away,
// travelling along direction, with spectral irradiance E(lambda) (W m^-2
// nm^-1) on a plane perpendicular to it. A Lambertian plane of reflectance rho
// tilted by theta from that plane has luminance rho E_v cos(theta) / pi.
//
// With angular_diameter 0 it is a delta light. With angular_diameter > 0 it is
// a disk of uniform radiance L = E / (pi sin^2 alpha), alpha half the angular
// diameter, so that the perpendicular irradiance is still E; sample_li then
// samples that cone uniformly by solid angle. Either way the light is only
// reached by next-event estimation: rays escaping the scene never hit it (the
// path tracer adds only the environment's radiance to them), so sample_li
// marks its samples delta (MIS weight 1 for them) and a mirror does not
// reflect the sun. This is exact for every surface that is not specular.
//
// Emission sampling (sample_le) and radiant_power use the disk of the scene's
// bounding sphere perpendicular to the direction, like UniformEnvironment.

#include "lights/light.h"
#include "spectral/spectrum.h"

namespace candela {

class DirectionalLight final : public Light {
 public:
  // direction: any non-zero vector, normalised here. angular_diameter in
  // radians, 0 <= angular_diameter < pi (std::invalid_argument otherwise).
  DirectionalLight(glm::vec3 direction, Spectrum irradiance, double angular_diameter, glm::vec3 scene_centre,
                   float scene_radius);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  // E over the scene's bounding disk: E pi r^2.
  double radiant_power() const override;
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return cos_half_angle_ >= 1.0; }
  std::string describe() const override;

  const glm::vec3& direction() const { return direction_; }  // of travel, unit

 private:
  glm::vec3 direction_;
  Spectrum irradiance_;
  double angular_diameter_;
  double cos_half_angle_;  // 1 for a delta light
  float solid_angle_;      // of the disk, 2 pi (1 - cos alpha); 0 for a delta light
  float radiance_scale_;   // L / E = 1 / (pi sin^2 alpha); 1 for a delta light
  glm::vec3 centre_;
  float radius_;
};

}  // namespace candela
