#include "lights/directional_light.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "geometry/frame.h"
#include "geometry/shape_sampling.h"
#include "photometry/photometry.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

// A direction uniform by solid angle in the cone of half angle alpha about
// unit axis, given 1 - cos alpha.
glm::vec3 sample_cone(const glm::vec3& axis, double one_minus_cos_alpha, const glm::vec2& u) {
  const double cos_theta = 1.0 - static_cast<double>(u.x) * one_minus_cos_alpha;
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  const double phi = 2.0 * std::numbers::pi * static_cast<double>(u.y);
  glm::vec3 t, b;
  orthonormal_basis(axis, t, b);
  return glm::normalize(static_cast<float>(sin_theta * std::cos(phi)) * t +
                        static_cast<float>(sin_theta * std::sin(phi)) * b + static_cast<float>(cos_theta) * axis);
}

}  // namespace

DirectionalLight::DirectionalLight(glm::vec3 direction, Spectrum irradiance, double angular_diameter,
                                   glm::vec3 scene_centre, float scene_radius)
    : irradiance_(std::move(irradiance)),
      angular_diameter_(angular_diameter),
      centre_(scene_centre),
      radius_(scene_radius > 0.0f ? scene_radius : 1.0f) {
  if (!is_usable_direction(direction)) throw std::invalid_argument("directional light direction must be a non-zero vector");
  if (!(angular_diameter >= 0.0 && angular_diameter < std::numbers::pi))
    throw std::invalid_argument("directional light angular diameter must be in [0, 180) degrees");
  direction_ = glm::normalize(direction);
  const double alpha = 0.5 * angular_diameter;
  const double s = std::sin(0.5 * alpha);
  const double one_minus_cos = 2.0 * s * s;
  cos_half_angle_ = 1.0 - one_minus_cos;
  solid_angle_ = static_cast<float>(2.0 * std::numbers::pi * one_minus_cos);
  const double sin_alpha = std::sin(alpha);
  radiance_scale_ = alpha > 0.0 ? static_cast<float>(1.0 / (std::numbers::pi * sin_alpha * sin_alpha)) : 1.0f;
}

std::optional<LightLiSample> DirectionalLight::sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                                         const SampledWavelengths& lambda) const {
  LightLiSample s;
  if (solid_angle_ > 0.0f) {
    s.wi = sample_cone(-direction_, 1.0 - cos_half_angle_, u);
    s.pdf = 1.0f / solid_angle_;
  } else {
    s.wi = -direction_;
    s.pdf = 1.0f;
  }
  s.delta = true;  // NEE only: escaping rays never reach it (see the header)
  s.distance = std::numeric_limits<float>::infinity();
  s.p_light = ctx.p + s.wi * (2.0f * radius_ + glm::length(ctx.p - centre_));
  s.radiance = irradiance_.sample(lambda) * radiance_scale_;
  return s;
}

std::optional<LightLeSample> DirectionalLight::sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                                         const SampledWavelengths& lambda) const {
  // Origin uniform on the disk of the bounding sphere perpendicular to the
  // central direction, one radius before the centre.
  LightLeSample s;
  glm::vec3 t, b;
  orthonormal_basis(direction_, t, b);
  const glm::vec2 d = sample_concentric_disk(u_position) * radius_;
  s.origin = centre_ - direction_ * radius_ + d.x * t + d.y * b;
  s.normal = direction_;
  s.pdf_position = 1.0f / (std::numbers::pi_v<float> * radius_ * radius_);
  if (solid_angle_ > 0.0f) {
    s.direction = sample_cone(direction_, 1.0 - cos_half_angle_, u_direction);
    s.pdf_direction = 1.0f / solid_angle_;
  } else {
    s.direction = direction_;
    s.pdf_direction = 1.0f;  // delta in direction
  }
  s.radiance = irradiance_.sample(lambda) * radiance_scale_;
  return s;
}

double DirectionalLight::radiant_power() const {
  const double r = radius_;
  return std::numbers::pi * r * r * integrate(irradiance_, kLambdaMin, kLambdaMax);
}

LuminousFlux DirectionalLight::luminous_flux() const {
  const double r = radius_;
  return {std::numbers::pi * r * r * illuminance(irradiance_).value};
}

std::string DirectionalLight::describe() const {
  std::ostringstream s;
  s << "directional light toward (" << direction_.x << ", " << direction_.y << ", " << direction_.z << "), "
    << illuminance(irradiance_).value << " lx";
  if (angular_diameter_ > 0.0) s << ", angular diameter " << angular_diameter_ * 180.0 / std::numbers::pi << " deg";
  return s.str();
}

}  // namespace candela
