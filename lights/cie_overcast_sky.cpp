#include "lights/cie_overcast_sky.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "geometry/frame.h"
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"
#include "spectral/cie_illuminants.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

bool has_normal(const LightSampleContext& ctx) { return glm::dot(ctx.n, ctx.n) > 0.0f; }

// int L d omega over the sky, per unit L_z: 2 pi int_0^1 (1 + 2 mu) / 3 d mu = 4 pi / 3.
constexpr double kSkySolidAngleIntegral = 4.0 * std::numbers::pi / 3.0;

glm::vec3 checked_up(glm::vec3 up) {
  if (!is_usable_direction(up)) throw std::invalid_argument("the overcast sky's up direction must be a non-zero vector");
  return glm::normalize(up);
}

}  // namespace

CieOvercastSky::CieOvercastSky(Luminance zenith, const Spectrum& shape, glm::vec3 scene_centre, float scene_radius,
                               glm::vec3 up)
    : zenith_(zenith.value),
      shape_(scale_to_photometric(shape, 1.0)),
      centre_(scene_centre),
      radius_(scene_radius > 0.0f ? scene_radius : 1.0f),
      up_(checked_up(up)) {
  if (!(std::isfinite(zenith_) && zenith_ >= 0.0))
    throw std::invalid_argument("the overcast sky's zenith luminance must be finite and non-negative");
  orthonormal_basis(up_, t_, b_);
}

CieOvercastSky CieOvercastSky::from_horizontal_illuminance(Illuminance e_h, const Spectrum& shape,
                                                           glm::vec3 scene_centre, float scene_radius, glm::vec3 up) {
  if (!(std::isfinite(e_h.value) && e_h.value >= 0.0))
    throw std::invalid_argument("the overcast sky's horizontal illuminance must be finite and non-negative");
  return CieOvercastSky(zenith_luminance(e_h), shape, scene_centre, scene_radius, up);
}

Spectrum CieOvercastSky::default_shape() { return *cie_illuminant("D65"); }

Illuminance CieOvercastSky::horizontal_illuminance(Luminance zenith) {
  return {7.0 * std::numbers::pi * zenith.value / 9.0};
}

Luminance CieOvercastSky::zenith_luminance(Illuminance e_h) { return {9.0 * e_h.value / (7.0 * std::numbers::pi)}; }

double CieOvercastSky::luminance(const glm::vec3& d) const {
  const double mu = static_cast<double>(glm::dot(up_, d));
  if (!(mu >= 0.0)) return 0.0;
  return zenith_ * (1.0 + 2.0 * std::min(mu, 1.0)) / 3.0;
}

SampledSpectrum CieOvercastSky::radiance(const glm::vec3& d, const SampledWavelengths& lambda) const {
  return shape_.sample(lambda) * static_cast<float>(luminance(d));
}

glm::vec3 CieOvercastSky::sample_sky(const glm::vec2& u) const {
  // mu solves mu^2 + mu = 2 u: mu = (sqrt(1 + 8u) - 1) / 2, written without cancellation.
  const double ux = static_cast<double>(u.x);
  const double mu = 4.0 * ux / (1.0 + std::sqrt(1.0 + 8.0 * ux));
  const double r = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const double phi = 2.0 * std::numbers::pi * static_cast<double>(u.y);
  const glm::vec3 d = static_cast<float>(r * std::cos(phi)) * t_ + static_cast<float>(r * std::sin(phi)) * b_ +
                      static_cast<float>(mu) * up_;
  return glm::normalize(d);
}

float CieOvercastSky::sky_pdf(const glm::vec3& d) const {
  const float mu = glm::dot(up_, d);
  if (!(mu >= 0.0f)) return 0.0f;
  return (1.0f + 2.0f * std::min(mu, 1.0f)) * 0.25f * std::numbers::inv_pi_v<float>;
}

std::optional<LightLiSample> CieOvercastSky::sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                                       const SampledWavelengths& lambda) const {
  LightLiSample s;
  if (has_normal(ctx)) {
    if (u.x < 0.5f) {
      const glm::vec3 local = sample_cosine_hemisphere({std::min(2.0f * u.x, std::nextafter(1.0f, 0.0f)), u.y});
      glm::vec3 t, b;
      orthonormal_basis(ctx.n, t, b);
      s.wi = glm::normalize(local.x * t + local.y * b + local.z * ctx.n);
    } else {
      s.wi = sample_sky({std::min(2.0f * u.x - 1.0f, std::nextafter(1.0f, 0.0f)), u.y});
    }
  } else {
    s.wi = sample_sky(u);
  }
  s.pdf = pdf_li(ctx, s.wi);
  const double l = luminance(s.wi);
  if (!(s.pdf > 0.0f) || !(l > 0.0)) return std::nullopt;
  s.distance = std::numeric_limits<float>::infinity();
  s.p_light = ctx.p + s.wi * (2.0f * radius_ + glm::length(ctx.p - centre_));
  s.radiance = shape_.sample(lambda) * static_cast<float>(l);
  return s;
}

float CieOvercastSky::pdf_li(const LightSampleContext& ctx, const glm::vec3& wi) const {
  if (has_normal(ctx)) return 0.5f * cosine_hemisphere_pdf(glm::dot(wi, ctx.n)) + 0.5f * sky_pdf(wi);
  return sky_pdf(wi);
}

std::optional<LightLeSample> CieOvercastSky::sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                                       const SampledWavelengths& lambda) const {
  const glm::vec3 toward_sky = sample_sky(u_direction);
  const double l = luminance(toward_sky);
  if (!(l > 0.0)) return std::nullopt;
  LightLeSample s;
  const glm::vec3 w = -toward_sky;  // travel direction
  glm::vec3 t, b;
  orthonormal_basis(w, t, b);
  const glm::vec2 d = sample_concentric_disk(u_position) * radius_;
  s.origin = centre_ - w * radius_ + d.x * t + d.y * b;
  s.direction = w;
  s.normal = w;
  s.radiance = shape_.sample(lambda) * static_cast<float>(l);
  s.pdf_position = 1.0f / (std::numbers::pi_v<float> * radius_ * radius_);
  s.pdf_direction = sky_pdf(toward_sky);
  s.cos_emission = 1.0f;  // the disk faces the direction
  return s;
}

double CieOvercastSky::irradiance_bound() const {
  return kSkySolidAngleIntegral * zenith_ * integrate(shape_, kLambdaMin, kLambdaMax);
}

double CieOvercastSky::radiant_power() const {
  const double r = radius_;
  return std::numbers::pi * r * r * kSkySolidAngleIntegral * zenith_ * integrate(shape_, kLambdaMin, kLambdaMax);
}

LuminousFlux CieOvercastSky::luminous_flux() const {
  const double r = radius_;
  return {std::numbers::pi * r * r * kSkySolidAngleIntegral * zenith_};
}

std::string CieOvercastSky::describe() const {
  std::ostringstream s;
  s << "CIE overcast sky, zenith " << zenith_ << " cd/m2, horizon " << zenith_ / 3.0 << " cd/m2, horizontal illuminance "
    << horizontal_illuminance().value << " lx";
  return s.str();
}

}  // namespace candela
