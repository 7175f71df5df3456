#pragma once
// A spot light: a point source at position shining into a cone about
// direction. Its spectral intensity is I(lambda) (W sr^-1 nm^-1) on the axis
// and I(lambda) f(theta) at angle theta from it, with the falloff of glTF's
// KHR_lights_punctual:
//
//   f = 1                                   for theta <= falloff_start
//   f = ((cos theta - cos cone) / (cos falloff_start - cos cone))^2   between
//   f = 0                                   for theta >= cone_angle
//
// (cone_angle is the half angle of the beam, glTF's outerConeAngle;
// falloff_start its innerConeAngle; equal angles give a hard edge.) The beam's
// solid angle integral f d omega has the closed form
//   2 pi [(1 - cos falloff_start) + (cos falloff_start - cos cone) / 3],
// so the luminous flux is that times the axial luminous intensity (cd).

#include "lights/light.h"
#include "spectral/spectrum.h"

namespace candela {

// integral f(theta) d omega over the sphere, sr (angles in radians, 0 <=
// falloff_start <= cone_angle <= pi). With no falloff: 2 pi (1 - cos cone).
double spot_beam_solid_angle(double cone_angle, double falloff_start);

class SpotLight final : public Light {
 public:
  // direction: any non-zero vector (normalised here). Angles in radians with
  // 0 < cone_angle <= pi and 0 <= falloff_start <= cone_angle; throws
  // std::invalid_argument otherwise. axial_intensity: W sr^-1 nm^-1.
  SpotLight(glm::vec3 position, glm::vec3 direction, double cone_angle, double falloff_start,
            Spectrum axial_intensity);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  // Directions uniform in the cone (pdf 1 / (2 pi (1 - cos cone))), radiance I f(theta).
  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  std::optional<LightBounds> bounds() const override;  // the intensity on the axis
  Spectrum emission_spectrum() const override { return intensity_; }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return true; }
  std::string describe() const override;

  // f(theta) for cos_theta = dot(direction, w), w unit and leaving the light.
  float falloff(float cos_theta) const;
  const glm::vec3& position() const { return position_; }
  const glm::vec3& direction() const { return direction_; }

 private:
  glm::vec3 position_, direction_;
  double cone_angle_, falloff_start_;
  float cos_cone_, cos_falloff_start_;
  Spectrum intensity_;
};

}  // namespace candela
