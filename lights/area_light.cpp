#include "lights/area_light.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>

#include "geometry/frame.h"
#include "geometry/mesh_uv.h"
#include "spectral/tabulated_spectrum.h"

#include <stdexcept>
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"
#include "spectral/spectral_integration.h"

namespace candela {

AreaLight::AreaLight(const GeometryScene* geometry, std::uint32_t shape_index, Spectrum radiance, bool two_sided)
    : geometry_(geometry), shape_index_(shape_index), radiance_(std::move(radiance)), two_sided_(two_sided) {}

namespace {

// The area mean of a textured emitter's radiance on 1 nm steps over 360-830 nm, from stratified area samples.
Spectrum mean_radiance(const GeometryScene& geometry, std::uint32_t shape, const TriangleMesh& mesh,
                       const TexturedEmission& texture) {
  constexpr int kSide = 64;  // 64 x 64 strata
  constexpr double kStart = 360.0, kEnd = 830.0;
  const int n = static_cast<int>(kEnd - kStart) + 1;
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const glm::vec2 u((static_cast<float>(i) + 0.5f) / kSide, (static_cast<float>(j) + 0.5f) / kSide);
      const AreaSample a = geometry.sample_shape_area(shape, u);
      const glm::vec2 uv = mesh_uv_at(mesh, a.primitive_index, a.position);
      for (int k = 0; k < n; ++k) sum[static_cast<std::size_t>(k)] += texture.radiance(uv, kStart + k);
    }
  for (double& v : sum) v /= static_cast<double>(kSide * kSide);
  return regular_tabulated_spectrum(kStart, 1.0, std::move(sum));
}

}  // namespace

AreaLight::AreaLight(const GeometryScene* geometry, std::uint32_t shape_index, TriangleMesh mesh,
                     std::shared_ptr<const TexturedEmission> texture, bool two_sided)
    : geometry_(geometry),
      shape_index_(shape_index),
      radiance_(mean_radiance(*geometry, shape_index, mesh, *texture)),
      two_sided_(two_sided),
      texture_(std::move(texture)),
      mesh_(std::move(mesh)) {}

SampledSpectrum AreaLight::radiance(const glm::vec3& n, const glm::vec3& w, glm::vec2 uv,
                                    const SampledWavelengths& lambda) const {
  if (!two_sided_ && glm::dot(n, w) <= 0.0f) return SampledSpectrum(0.0f);
  return texture_ ? texture_->radiance(uv, lambda) : radiance_.sample(lambda);
}

SampledSpectrum AreaLight::radiance_at(std::uint32_t primitive, const glm::vec3& p, const SampledWavelengths& lambda) const {
  if (!texture_) return radiance_.sample(lambda);
  return texture_->radiance(mesh_uv_at(mesh_, primitive, p), lambda);
}

std::optional<LightLiSample> AreaLight::sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                                  const SampledWavelengths& lambda) const {
  const auto s = geometry_->sample_shape(shape_index_, ctx.p, u);
  if (!s || !(s->pdf_solid_angle > 0.0f) || !std::isfinite(s->pdf_solid_angle)) return std::nullopt;
  const glm::vec3 d = s->position - ctx.p;
  const float dist = glm::length(d);
  if (!(dist > 0.0f)) return std::nullopt;
  LightLiSample r;
  r.wi = d / dist;
  r.distance = dist;
  r.p_light = s->position;
  r.pdf = s->pdf_solid_angle;
  r.radiance = two_sided_ || glm::dot(s->normal, -r.wi) > 0.0f ? radiance_at(s->primitive_index, s->position, lambda)
                                                                : SampledSpectrum(0.0f);
  if (r.radiance.is_black()) return std::nullopt;
  return r;
}

float AreaLight::pdf_li(const LightSampleContext& ctx, const glm::vec3& p_light, const glm::vec3& n_light) const {
  return geometry_->shape_pdf(shape_index_, ctx.p, p_light, n_light);
}

std::optional<LightLeSample> AreaLight::sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                                  const SampledWavelengths& lambda) const {
  const AreaSample a = geometry_->sample_shape_area(shape_index_, u_position);
  glm::vec2 u = u_direction;
  glm::vec3 n = a.normal;
  float side_probability = 1.0f;
  if (two_sided_) {  // pick a side with probability 1/2, reusing u.x
    side_probability = 0.5f;
    if (u.x < 0.5f) {
      u.x *= 2.0f;
    } else {
      u.x = (u.x - 0.5f) * 2.0f;
      n = -n;
    }
  }
  const glm::vec3 local = sample_cosine_hemisphere(u);
  const Frame f = Frame::from_normal(n);
  LightLeSample s;
  s.origin = a.position;
  s.normal = n;
  s.direction = f.to_world(local);
  s.radiance = radiance_at(a.primitive_index, a.position, lambda);
  s.pdf_position = a.pdf_area;
  s.pdf_direction = cosine_hemisphere_pdf(local.z) * side_probability;
  s.cos_emission = local.z;  // cos between n and the direction, >= 0 by construction
  return s;
}

std::optional<LightBounds> AreaLight::bounds() const {
  LightBounds b;
  const Shape& shape = geometry_->shape(shape_index_);
  if (const auto* r = std::get_if<Rectangle>(&shape)) {
    b.centre = r->corner + 0.5f * (r->edge1 + r->edge2);
    b.radius = 0.5f * glm::length(r->edge1 + r->edge2);
    b.radius = std::max(b.radius, 0.5f * glm::length(r->edge1 - r->edge2));
  } else if (const auto* d = std::get_if<Disk>(&shape)) {
    b.centre = d->center, b.radius = d->radius;
  } else if (const auto* s = std::get_if<Sphere>(&shape)) {
    b.centre = s->center, b.radius = s->radius;
  } else {
    const auto& mesh = std::get<TriangleMesh>(shape);
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    b.centre = 0.5f * (lo + hi), b.radius = 0.5f * glm::length(hi - lo);
  }
  b.radius *= 1.0f + 1e-5f;  // float rounding of the centre
  b.peak_intensity = radiant_power() / ((two_sided_ ? 2.0 : 1.0) * std::numbers::pi);
  return b;
}

double AreaLight::radiant_power() const {
  const double sides = two_sided_ ? 2.0 : 1.0;
  return std::numbers::pi * sides * geometry_->shape_area(shape_index_) *
         integrate(radiance_.spectrum(), kLambdaMin, kLambdaMax);
}

LuminousFlux AreaLight::luminous_flux() const {
  const double sides = two_sided_ ? 2.0 : 1.0;
  return {std::numbers::pi * sides * geometry_->shape_area(shape_index_) * luminance(radiance_.spectrum()).value};
}

std::string AreaLight::describe() const {
  std::ostringstream s;
  s << "emitting shape #" << shape_index_ << ", " << luminance(radiance_.spectrum()).value << " cd/m2"
    << (texture_ ? " (textured; area mean)" : "")
    << (two_sided_ ? " (two-sided)" : "");
  return s.str();
}

}  // namespace candela
