#include "lights/directional_light.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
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

// The unit direction at polar angle theta and azimuth phi about axis (any
// non-zero length), built in double and rounded once to float.
glm::vec3 cone_direction(const glm::vec3& axis, double theta, double phi) {
  const glm::dvec3 a = glm::normalize(glm::dvec3(axis));
  glm::dvec3 t, b;
  orthonormal_basis(a, t, b);
  const double s = std::sin(theta);
  return glm::vec3(glm::normalize(s * std::cos(phi) * t + s * std::sin(phi) * b + std::cos(theta) * a));
}

// The polar angle and azimuth of a direction uniform by solid angle in the cone
// of half angle alpha, given 1 - cos alpha: 1 - cos theta = u1 (1 - cos alpha)
// and theta = 2 asin(sqrt((1 - cos theta) / 2)), exact near the axis too.
double cone_theta(double one_minus_cos_alpha, float u1) {
  return 2.0 * std::asin(std::sqrt(0.5 * static_cast<double>(u1) * one_minus_cos_alpha));
}
double cone_phi(float u2) { return 2.0 * std::numbers::pi * static_cast<double>(u2); }

}  // namespace

DirectionalLight::DirectionalLight(glm::vec3 direction, Spectrum irradiance, double angular_diameter,
                                   glm::vec3 scene_centre, float scene_radius)
    : irradiance_(std::move(irradiance)),
      angular_diameter_(angular_diameter),
      one_minus_cos_(0.0),
      sin2_alpha_(0.0),
      solid_angle_(0.0),
      radiance_scale_(1.0f),
      centre_(scene_centre),
      radius_(scene_radius > 0.0f ? scene_radius : 1.0f) {
  if (!is_usable_direction(direction)) throw std::invalid_argument("directional light direction must be a non-zero vector");
  if (!(angular_diameter >= 0.0 && angular_diameter < std::numbers::pi))
    throw std::invalid_argument("directional light angular diameter must be in [0, 180) degrees");
  direction_ = glm::normalize(direction);
  const double alpha = 0.5 * angular_diameter;
  if (alpha >= kMinHalfAngle) {
    const double s = std::sin(0.5 * alpha);
    one_minus_cos_ = 2.0 * s * s;  // without the cancellation of 1 - cos alpha
    const double sin_alpha = std::sin(alpha);
    sin2_alpha_ = sin_alpha * sin_alpha;
    solid_angle_ = 2.0 * std::numbers::pi * one_minus_cos_;
    radiance_scale_ = static_cast<float>(1.0 / (std::numbers::pi * sin2_alpha_));
  }
}

bool DirectionalLight::in_cone(const glm::vec3& wi) const {
  if (is_delta()) return false;
  const glm::dvec3 w(wi), a(-direction_);
  if (!(glm::dot(w, a) > 0.0)) return false;  // alpha < 90 deg; also rejects NaN
  const glm::dvec3 x = glm::cross(w, a);      // |x|^2 = sin^2(theta) |w|^2 |a|^2
  return glm::dot(x, x) <= sin2_alpha_ * glm::dot(w, w) * glm::dot(a, a);
}

std::optional<LightLiSample> DirectionalLight::sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                                         const SampledWavelengths& lambda) const {
  LightLiSample s;
  if (is_delta()) {
    s.wi = -direction_;
    s.pdf = 1.0f;
    s.delta = true;  // next-event estimation only: escaped rays never see it
  } else {
    // Uniform in the cone. Rounding to float can put a direction sampled at
    // the rim just outside (1.5e-6 of them for the sun, 7.6e-4 for a 0.001 deg
    // disk); it is pulled in by a relative 1e-6 .. 10 % of its angle (in the
    // end onto the axis), so that the sample is one that pdf_li and radiance()
    // count as in the cone.
    const double theta = cone_theta(one_minus_cos_, u.x), phi = cone_phi(u.y);
    s.wi = -direction_;
    for (const double shrink : {1.0, 1.0 - 1e-6, 1.0 - 1e-5, 1.0 - 1e-4, 1.0 - 1e-3, 0.99, 0.9}) {
      const glm::vec3 w = cone_direction(-direction_, theta * shrink, phi);
      if (in_cone(w)) {
        s.wi = w;
        break;
      }
    }
    s.pdf = static_cast<float>(1.0 / solid_angle_);
    s.delta = false;  // a disk: MIS with BSDF sampling, whose escaped rays see radiance()
  }
  s.distance = std::numeric_limits<float>::infinity();
  s.p_light = ctx.p + s.wi * (2.0f * radius_ + glm::length(ctx.p - centre_));
  s.radiance = irradiance_.sample(lambda) * radiance_scale_;
  return s;
}

float DirectionalLight::pdf_li(const LightSampleContext&, const glm::vec3& wi) const {
  return in_cone(wi) ? static_cast<float>(1.0 / solid_angle_) : 0.0f;
}

SampledSpectrum DirectionalLight::radiance(const glm::vec3& wi, const SampledWavelengths& lambda) const {
  return in_cone(wi) ? irradiance_.sample(lambda) * radiance_scale_ : SampledSpectrum(0.0f);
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
  if (!is_delta()) {
    s.direction = cone_direction(direction_, cone_theta(one_minus_cos_, u_direction.x), cone_phi(u_direction.y));
    s.pdf_direction = static_cast<float>(1.0 / solid_angle_);
    // The disk faces the cone's axis, so the ray crosses it at theta from its
    // normal: 1 - cos theta = u1 (1 - cos alpha), without cancellation.
    s.cos_emission = static_cast<float>(1.0 - static_cast<double>(u_direction.x) * one_minus_cos_);
  } else {
    s.direction = direction_;
    s.pdf_direction = 1.0f;  // delta in direction
    s.cos_emission = 1.0f;
  }
  s.radiance = irradiance_.sample(lambda) * radiance_scale_;
  return s;
}

double DirectionalLight::irradiance_bound() const { return integrate(irradiance_, kLambdaMin, kLambdaMax); }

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
  if (!is_delta()) s << ", luminance " << illuminance(irradiance_).value * radiance_scale_ << " cd/m2";
  return s.str();
}

}  // namespace candela
