#include "lights/point_light.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>

#include "lights/punctual_sample.h"
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"
#include "spectral/spectral_integration.h"

namespace candela {

PointLight::PointLight(glm::vec3 position, Spectrum intensity)
    : position_(position), intensity_(std::move(intensity)) {}

std::optional<LightLiSample> PointLight::sample_li(const LightSampleContext& ctx, const glm::vec2&,
                                                   const SampledWavelengths& lambda) const {
  auto s = punctual_sample(position_, ctx.p);
  if (s) s->radiance = intensity_.sample(lambda) / (s->distance * s->distance);
  return s;
}

std::optional<LightLeSample> PointLight::sample_le(const glm::vec2&, const glm::vec2& u_direction,
                                                   const SampledWavelengths& lambda) const {
  LightLeSample s;
  s.origin = position_;
  s.direction = sample_uniform_sphere(u_direction);
  s.radiance = intensity_.sample(lambda);
  s.pdf_position = 1.0f;
  s.pdf_direction = uniform_sphere_pdf();
  s.cos_emission = 1.0f;  // no surface: normal stays zero
  return s;
}

std::optional<LightBounds> PointLight::bounds() const {
  return LightBounds{position_, 0.0f, radiant_power() / (4.0 * std::numbers::pi)};
}

double PointLight::radiant_power() const {
  return 4.0 * std::numbers::pi * integrate(intensity_.spectrum(), kLambdaMin, kLambdaMax);
}

LuminousFlux PointLight::luminous_flux() const {
  return {4.0 * std::numbers::pi * luminous_intensity(intensity_.spectrum()).value};
}

std::string PointLight::describe() const {
  std::ostringstream s;
  s << "point light at (" << position_.x << ", " << position_.y << ", " << position_.z << "), "
    << luminous_intensity(intensity_.spectrum()).value << " cd";
  return s.str();
}

}  // namespace candela
