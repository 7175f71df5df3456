#include "lights/uniform_environment.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <sstream>

#include "geometry/frame.h"
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

bool has_normal(const LightSampleContext& ctx) { return glm::dot(ctx.n, ctx.n) > 0.0f; }

}  // namespace

UniformEnvironment::UniformEnvironment(Spectrum radiance, glm::vec3 scene_centre, float scene_radius)
    : radiance_(std::move(radiance)), centre_(scene_centre), radius_(scene_radius > 0.0f ? scene_radius : 1.0f) {}

std::optional<LightLiSample> UniformEnvironment::sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                                           const SampledWavelengths& lambda) const {
  LightLiSample s;
  if (has_normal(ctx)) {
    const glm::vec3 local = sample_cosine_hemisphere(u);
    glm::vec3 t, b;
    orthonormal_basis(ctx.n, t, b);
    s.wi = glm::normalize(local.x * t + local.y * b + local.z * ctx.n);
    s.pdf = cosine_hemisphere_pdf(local.z);
  } else {
    s.wi = sample_uniform_sphere(u);
    s.pdf = uniform_sphere_pdf();
  }
  if (!(s.pdf > 0.0f)) return std::nullopt;
  s.distance = std::numeric_limits<float>::infinity();
  s.p_light = ctx.p + s.wi * (2.0f * radius_ + glm::length(ctx.p - centre_));
  s.radiance = radiance_.sample(lambda);
  return s;
}

SampledSpectrum UniformEnvironment::radiance(const glm::vec3&, const SampledWavelengths& lambda) const {
  return radiance_.sample(lambda);
}

float UniformEnvironment::pdf_li(const LightSampleContext& ctx, const glm::vec3& wi) const {
  if (has_normal(ctx)) return cosine_hemisphere_pdf(glm::dot(wi, ctx.n));
  return uniform_sphere_pdf();
}

std::optional<LightLeSample> UniformEnvironment::sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                                           const SampledWavelengths& lambda) const {
  // Direction uniform over the sphere; origin uniform on the disk of the
  // scene's bounding sphere perpendicular to it, one radius outside.
  LightLeSample s;
  const glm::vec3 w = -sample_uniform_sphere(u_direction);  // travel direction
  glm::vec3 t, b;
  orthonormal_basis(w, t, b);
  const glm::vec2 d = sample_concentric_disk(u_position) * radius_;
  s.origin = centre_ - w * radius_ + d.x * t + d.y * b;
  s.direction = w;
  s.normal = w;
  s.radiance = radiance_.sample(lambda);
  s.pdf_position = 1.0f / (std::numbers::pi_v<float> * radius_ * radius_);
  s.pdf_direction = uniform_sphere_pdf();
  s.cos_emission = 1.0f;  // the disk faces the direction
  return s;
}

double UniformEnvironment::irradiance_bound() const {
  return std::numbers::pi * integrate(radiance_.spectrum(), kLambdaMin, kLambdaMax);
}

double UniformEnvironment::radiant_power() const {
  // Power entering the bounding sphere: from each direction (4 pi sr) radiance L crosses the sphere's
  // cross-section pi r^2, so 4 pi^2 r^2 L: the expectation of sample_le's weights L / (pdf_pos pdf_dir).
  const double r = radius_;
  return 4.0 * std::numbers::pi * std::numbers::pi * r * r * integrate(radiance_.spectrum(), kLambdaMin, kLambdaMax);
}

LuminousFlux UniformEnvironment::luminous_flux() const {
  const double r = radius_;
  return {4.0 * std::numbers::pi * std::numbers::pi * r * r * luminance(radiance_.spectrum()).value};
}

std::string UniformEnvironment::describe() const {
  std::ostringstream s;
  s << "uniform environment, " << luminance(radiance_.spectrum()).value << " cd/m2";
  return s.str();
}

}  // namespace candela
