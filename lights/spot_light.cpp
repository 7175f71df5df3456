#include "lights/spot_light.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "lights/punctual_sample.h"
#include "geometry/frame.h"
#include "photometry/photometry.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

// 1 - cos(x) without cancellation for small x.
double one_minus_cos(double x) {
  const double s = std::sin(0.5 * x);
  return 2.0 * s * s;
}

}  // namespace

double spot_beam_solid_angle(double cone_angle, double falloff_start) {
  // integral over cos theta of f, times 2 pi: the plateau, then the squared ramp
  // in cos theta, whose integral is a third of its width.
  const double plateau = one_minus_cos(falloff_start);
  const double ramp = one_minus_cos(cone_angle) - plateau;  // cos falloff_start - cos cone
  return 2.0 * std::numbers::pi * (plateau + ramp / 3.0);
}

SpotLight::SpotLight(glm::vec3 position, glm::vec3 direction, double cone_angle, double falloff_start,
                     Spectrum axial_intensity)
    : position_(position),
      cone_angle_(cone_angle),
      falloff_start_(falloff_start),
      intensity_(std::move(axial_intensity)) {
  if (!is_usable_direction(direction)) throw std::invalid_argument("spot light direction must be a non-zero vector");
  if (!(cone_angle > 0.0 && cone_angle <= std::numbers::pi))
    throw std::invalid_argument("spot light cone angle must be in (0, 180] degrees");
  if (!(falloff_start >= 0.0 && falloff_start <= cone_angle))
    throw std::invalid_argument("spot light falloff start must be in [0, cone angle]");
  direction_ = glm::normalize(direction);
  cos_cone_ = static_cast<float>(std::cos(cone_angle));
  cos_falloff_start_ = static_cast<float>(std::cos(falloff_start));
}

float SpotLight::falloff(float cos_theta) const {
  if (cos_theta >= cos_falloff_start_) return 1.0f;
  if (cos_theta <= cos_cone_) return 0.0f;
  const float t = (cos_theta - cos_cone_) / (cos_falloff_start_ - cos_cone_);
  return t * t;
}

std::optional<LightLiSample> SpotLight::sample_li(const LightSampleContext& ctx, const glm::vec2&,
                                                  const SampledWavelengths& lambda) const {
  auto s = punctual_sample(position_, ctx.p);
  if (!s) return std::nullopt;
  const float f = falloff(glm::dot(direction_, -s->wi));
  if (!(f > 0.0f)) return std::nullopt;
  s->radiance = intensity_.sample(lambda) * (f / (s->distance * s->distance));
  return s;
}

std::optional<LightLeSample> SpotLight::sample_le(const glm::vec2&, const glm::vec2& u_direction,
                                                  const SampledWavelengths& lambda) const {
  const double width = one_minus_cos(cone_angle_);
  const double cos_theta = 1.0 - static_cast<double>(u_direction.x) * width;
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * std::numbers::pi * static_cast<double>(u_direction.y);
  glm::vec3 t, b;
  orthonormal_basis(direction_, t, b);
  LightLeSample s;
  s.origin = position_;
  s.direction = glm::normalize(static_cast<float>(sin_theta * std::cos(phi)) * t +
                               static_cast<float>(sin_theta * std::sin(phi)) * b +
                               static_cast<float>(cos_theta) * direction_);
  s.radiance = intensity_.sample(lambda) * falloff(static_cast<float>(cos_theta));
  s.pdf_position = 1.0f;
  s.pdf_direction = static_cast<float>(1.0 / (2.0 * std::numbers::pi * width));
  s.cos_emission = 1.0f;  // no surface: normal stays zero
  return s;
}

std::optional<LightBounds> SpotLight::bounds() const {
  return LightBounds{position_, 0.0f, integrate(intensity_, kLambdaMin, kLambdaMax)};
}

double SpotLight::radiant_power() const {
  return spot_beam_solid_angle(cone_angle_, falloff_start_) * integrate(intensity_, kLambdaMin, kLambdaMax);
}

LuminousFlux SpotLight::luminous_flux() const {
  return {spot_beam_solid_angle(cone_angle_, falloff_start_) * luminous_intensity(intensity_).value};
}

std::string SpotLight::describe() const {
  std::ostringstream s;
  s << "spot light at (" << position_.x << ", " << position_.y << ", " << position_.z << ") toward ("
    << direction_.x << ", " << direction_.y << ", " << direction_.z << "), cone "
    << cone_angle_ * 180.0 / std::numbers::pi << " deg (falloff from " << falloff_start_ * 180.0 / std::numbers::pi
    << " deg), " << luminous_intensity(intensity_).value << " cd on axis";
  return s.str();
}

}  // namespace candela
