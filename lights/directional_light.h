#pragma once
// A directional light (a sun): light arriving from infinitely far away,
// travelling along direction, with spectral irradiance E(lambda) (W m^-2
// nm^-1) on a plane perpendicular to it. A Lambertian plane of reflectance rho
// tilted by theta from that plane has luminance rho E_v cos(theta) / pi.
//
// With angular_diameter 0 it is a delta light: next-event estimation alone
// reaches it (sample_li marks its sample delta), and escaped rays never see it
// (radiance and pdf_li are 0; the scene does not list it as a light at
// infinity).
//
// With angular_diameter 2 alpha > 0 it is a disk of directions (a cone of half
// angle alpha about -direction) of uniform radiance L(lambda), zero outside.
// The irradiance on the plane facing it is the cosine-weighted (projected)
// solid angle of the cone times L:
//
//   E = int_cone L cos(theta) d omega = L int_0^2pi int_0^alpha cos(theta) sin(theta) d theta d phi
//     = L pi sin^2(alpha),       so      L = E / (pi sin^2 alpha),
//
// the same for luminance, L_v = E_v / (pi sin^2 alpha) (cd/m^2 from lx). For
// the sun, 2 alpha = 0.53 deg, 100 klx gives 1.49e9 cd/m^2. (E / Omega, with
// the solid angle Omega = 2 pi (1 - cos alpha), is close but not exact: it
// is smaller by (1 + cos alpha) / 2.) A plane whose normal is at theta_n from
// the axis, with the whole cap above its horizon, receives exactly
// E cos(theta_n), because int_cone omega d omega = pi sin^2(alpha) axis.
//
// Such a sun is a light at infinity (InfiniteLight): an escaped ray whose
// direction lies in the cone sees L, so a mirror reflects the disk and glossy
// surfaces get its highlight through BSDF sampling too, MIS-weighted against
// next-event estimation. sample_li samples the cone uniformly by solid angle
// (cos theta = 1 - u1 (1 - cos alpha), phi = 2 pi u2: the inverse of the cap's
// CDF, pbrt-v4 section A.5.6, SampleUniformCone) with pdf 1 / Omega, and
// pdf_li returns 1 / Omega inside the cone, 0 outside; MIS weights with the
// power heuristic (Veach 1997, ch. 9). Whether a direction lies in the cone is
// decided in double from sin^2 = |w x axis|^2 / (|w|^2 |axis|^2), which does
// not suffer the cancellation of 1 - cos near the axis and ignores the
// rounding of |w|; a sampled float direction that rounding puts just outside
// (1.5e-6 of the samples for the sun) is pulled back in, so every sample_li
// direction has pdf_li == pdf and radiance == the sample's radiance.
//
// A cone of half angle below kMinHalfAngle (1e-6 rad, 0.2 arcsec: a few float
// ulps of direction, too narrow for a float ray to find and with a pdf whose
// square would overflow float) is treated as a delta light.
//
// Emission sampling (sample_le) and radiant_power use the disk of the scene's
// bounding sphere perpendicular to the direction, like UniformEnvironment.
// With an angular diameter the photon leaves that disk at theta from its
// normal (cos_emission = cos theta), so the flux through it stays E pi r^2:
// the cone's projected solid angle pi sin^2 alpha times L, not Omega L.

#include "lights/infinite_light.h"
#include "spectral/spectrum.h"

namespace candela {

class DirectionalLight final : public InfiniteLight {
 public:
  static constexpr double kMinHalfAngle = 1e-6;  // rad; narrower cones are delta lights

  // direction: any non-zero vector, normalised here. angular_diameter in
  // radians, 0 <= angular_diameter < pi (std::invalid_argument otherwise).
  DirectionalLight(glm::vec3 direction, Spectrum irradiance, double angular_diameter, glm::vec3 scene_centre,
                   float scene_radius);

  // Delta: wi = -direction, pdf 1, radiance E. Disk: uniform in the cone, pdf
  // 1 / Omega, radiance L = E / (pi sin^2 alpha), not delta (MIS applies).
  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  // 1 / Omega for wi in the cone, 0 outside (and always 0 for a delta light).
  float pdf_li(const LightSampleContext& ctx, const glm::vec3& wi) const override;
  // L(lambda) for wi in the cone, 0 outside (and always 0 for a delta light).
  SampledSpectrum radiance(const glm::vec3& wi, const SampledWavelengths& lambda) const override;

  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  // E over the scene's bounding disk: E pi r^2.
  double radiant_power() const override;
  double irradiance_bound() const override;  // the irradiance on a plane facing it
  Spectrum emission_spectrum() const override { return irradiance_; }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return solid_angle_ <= 0.0; }
  std::string describe() const override;

  const glm::vec3& direction() const { return direction_; }  // of travel, unit
  // True when unit-or-not direction wi (toward the light) lies in the cone; false for a delta light.
  bool in_cone(const glm::vec3& wi) const;

 private:
  glm::vec3 direction_;
  Spectrum irradiance_;
  double angular_diameter_;
  double one_minus_cos_;   // 1 - cos alpha, 0 for a delta light
  double sin2_alpha_;      // sin^2 alpha, 0 for a delta light
  double solid_angle_;     // of the cone, 2 pi (1 - cos alpha); 0 for a delta light
  float radiance_scale_;   // L / E = 1 / (pi sin^2 alpha); 1 for a delta light
  glm::vec3 centre_;
  float radius_;
};

}  // namespace candela
