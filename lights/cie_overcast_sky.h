#pragma once
// The CIE standard overcast sky (Moon & Spencer 1942; CIE S 011 sky type 16):
// luminance depends only on the elevation theta_el above the horizon,
//
//   L(theta_el) = L_z (1 + 2 sin theta_el) / 3      (cd/m^2),
//
// L_z at the zenith, L_z / 3 on the horizon; below the horizon the sky is
// black (0: no ground is modelled -- put geometry there for one). With
// mu = sin theta_el = cos(zenith angle), the unobstructed horizontal
// illuminance is
//
//   E_h = int_sky L cos(zenith) d omega = 2 pi int_0^1 L_z (1 + 2 mu) / 3 mu d mu
//       = (2 pi L_z / 3) (1/2 + 2/3) = 7 pi L_z / 9,
//
// so a sky can be given by L_z or by E_h (L_z = 9 E_h / (7 pi)). The spectral
// radiance is s(lambda) L(theta_el), s = scale_to_photometric(shape, 1) (1
// cd/m^2 per unit; shape defaults to D65), so the luminances are true cd/m^2.
//
// Sampling. The sky's own distribution is sampled exactly: pdf = (1 + 2 mu) /
// (4 pi) over the upper hemisphere (int (1 + 2 mu) d omega = 4 pi), with
// F(mu) = (mu + mu^2) / 2 inverted in closed form. sample_li with a normal in
// the context takes, with probability 1/2 each, a cosine-weighted direction
// about the normal or a sky-distributed one (one-sample mixture; pdf the
// average of both, pdf_li), so both an up-facing floor and a wall or tilted
// surface get low variance; without a normal it samples the sky alone (then
// L / pdf = 4 pi L_z / 3, constant). Samples below the horizon carry no light
// and are returned as nullopt.
//
// Like UniformEnvironment it is an InfiniteLight: escaped rays take radiance(d,
// lambda) for their direction d; sample_le starts photons on the disk of the
// scene's bounding sphere perpendicular to a sky-distributed direction; and
// radiant_power / luminous_flux are the power entering the bounding sphere,
// pi r^2 int L d omega = pi r^2 (4 pi L_z / 3) (the expectation of sample_le's
// weight).
//
// Scene format (the lead wires it; keys this class expects):
//   {"type": "cie_overcast_sky",
//    "zenith_luminance": cd/m2  | "horizontal_illuminance": lx   (exactly one),
//    "spectrum": <spectrum>    shape only, default D65,
//    "up": [0, 1, 0]           optional zenith direction}

#include "lights/infinite_light.h"
#include "photometry/units.h"
#include "spectral/spectrum.h"

namespace candela {

class CieOvercastSky final : public InfiniteLight {
 public:
  // zenith: L_z >= 0 and finite; shape with luminous content; up non-zero
  // (normalised here). Throws std::invalid_argument otherwise. scene_centre
  // and scene_radius bound the scene (emission sampling and power).
  CieOvercastSky(Luminance zenith, const Spectrum& shape, glm::vec3 scene_centre, float scene_radius,
                 glm::vec3 up = {0.0f, 1.0f, 0.0f});
  static CieOvercastSky from_horizontal_illuminance(Illuminance e_h, const Spectrum& shape, glm::vec3 scene_centre,
                                                    float scene_radius, glm::vec3 up = {0.0f, 1.0f, 0.0f});
  // D65, the default shape.
  static Spectrum default_shape();
  static Illuminance horizontal_illuminance(Luminance zenith);  // 7 pi L_z / 9
  static Luminance zenith_luminance(Illuminance e_h);           // 9 E_h / (7 pi)

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  // The solid-angle pdf sample_li has for direction wi (unit, toward the sky).
  float pdf_li(const LightSampleContext& ctx, const glm::vec3& wi) const override;
  // Luminance (cd/m^2) of the sky seen along unit direction d (an escaped ray's direction).
  double luminance(const glm::vec3& d) const;
  // Spectral radiance arriving from the sky along unit direction d.
  SampledSpectrum radiance(const glm::vec3& d, const SampledWavelengths& lambda) const override;

  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  double irradiance_bound() const override;  // on a horizontal plane: radiant_power over the disk pi r^2
  Spectrum emission_spectrum() const override { return shape_; }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return false; }
  std::string describe() const override;

  Luminance zenith_luminance() const { return {zenith_}; }
  Illuminance horizontal_illuminance() const { return horizontal_illuminance(zenith_luminance()); }
  const glm::vec3& up() const { return up_; }
  const Spectrum& spectral_shape() const { return shape_; }  // s: 1 cd/m^2 per unit

 private:
  glm::vec3 sample_sky(const glm::vec2& u) const;
  float sky_pdf(const glm::vec3& d) const;

  double zenith_;
  Spectrum shape_;
  glm::vec3 centre_;
  float radius_;
  glm::vec3 up_, t_, b_;
};

}  // namespace candela
