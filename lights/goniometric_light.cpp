#include "lights/goniometric_light.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "lights/punctual_sample.h"
#include "photometry/photometry.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

glm::dmat3 checked_rotation(const glm::mat3& r) {
  const glm::dmat3 m(r);
  const glm::dmat3 should_be_identity = glm::transpose(m) * m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(std::abs(should_be_identity[i][j] - (i == j ? 1.0 : 0.0)) <= 1e-4))
        throw std::invalid_argument("a goniometric light's rotation must be orthonormal");
  if (!(std::abs(glm::determinant(m) - 1.0) <= 1e-4))
    throw std::invalid_argument("a goniometric light's rotation must be proper (determinant +1, no mirroring)");
  return m;
}

}  // namespace

glm::dvec3 c_gamma_direction(double c_deg, double gamma_deg) {
  const double c = c_deg * kDegree, g = gamma_deg * kDegree;
  const double s = std::sin(g);
  return {s * std::cos(c), -std::cos(g), -s * std::sin(c)};
}

CGamma direction_c_gamma(const glm::dvec3& w) {
  CGamma a;
  a.gamma_deg = std::acos(std::clamp(-w.y, -1.0, 1.0)) / kDegree;
  double c = std::atan2(-w.z, w.x) / kDegree;
  if (c < 0.0) c += 360.0;
  if (c >= 360.0) c -= 360.0;
  a.c_deg = c;
  return a;
}

GoniometricLight::GoniometricLight(glm::vec3 position, const glm::mat3& rotation, CandelaTable table,
                                   const Spectrum& shape, GoniometricOptions options)
    : position_(position),
      rotation_(checked_rotation(rotation)),
      to_local_(glm::transpose(rotation_)),
      table_(std::move(table)),
      shape_(scale_to_photometric(shape, 1.0)),
      options_(std::move(options)) {
  if (options_.flux_lm) {
    const double target = *options_.flux_lm;
    if (!(std::isfinite(target) && target > 0.0))
      throw std::invalid_argument("a goniometric light's requested flux must be positive");
    if (!(table_.luminous_flux() > 0.0))
      throw std::invalid_argument("cannot rescale a candela table of zero flux to a requested flux");
    rescale_ = target / table_.luminous_flux();
    table_ = table_.scaled(rescale_);
  }
  shape_integral_ = integrate(shape_, kLambdaMin, kLambdaMax);

  const auto& c = table_.c_angles();
  const auto& g = table_.gamma_angles();
  for (const double a : g) cos_gamma_.push_back(std::cos(a * kDegree));
  const std::size_t nc = c.size() - 1, ng = g.size() - 1;
  cdf_.assign(nc * ng + 1, 0.0);
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t j = 0; j < ng; ++j) {
      const std::size_t k = i * ng + j;
      cdf_[k + 1] = cdf_[k] + std::max(0.0, table_.cell_flux(i, j));
    }
  total_flux_ = cdf_.back();
  if (total_flux_ > 0.0) {
    for (double& v : cdf_) v /= total_flux_;
    cdf_.back() = 1.0;
  }
}

GoniometricLight GoniometricLight::from_ies(const IesFile& file, glm::vec3 position, const glm::mat3& rotation,
                                            const Spectrum& shape, std::optional<double> flux_lm, double tilt_deg) {
  if (!file.tilt)
    return GoniometricLight(position, rotation, file.table(), shape, {flux_lm, file.lamp_lumens(), file.file_name, {}});
  const double k = file.tilt_factor(tilt_deg);
  return GoniometricLight(position, rotation, file.table().scaled(k), shape,
                          {flux_lm, file.lamp_lumens(), file.file_name, k});
}

GoniometricLight GoniometricLight::from_eulumdat(const EulumdatFile& file, glm::vec3 position,
                                                 const glm::mat3& rotation, const Spectrum& shape,
                                                 std::optional<double> flux_lm) {
  return GoniometricLight(position, rotation, file.table(), shape, {flux_lm, file.lamp_lumens(), file.file_name, {}});
}

double GoniometricLight::intensity(const glm::vec3& w) const {
  const glm::dvec3 local = glm::normalize(to_local_ * glm::dvec3(w));
  const CGamma a = direction_c_gamma(local);
  return table_.intensity(a.c_deg, a.gamma_deg);
}

std::optional<LightLiSample> GoniometricLight::sample_li(const LightSampleContext& ctx, const glm::vec2&,
                                                         const SampledWavelengths& lambda) const {
  auto s = punctual_sample(position_, ctx.p);
  if (!s) return std::nullopt;
  const double i = intensity(-s->wi);
  if (!(i > 0.0)) return std::nullopt;
  const double d2 = static_cast<double>(s->distance) * static_cast<double>(s->distance);
  s->radiance = shape_.sample(lambda) * static_cast<float>(i / d2);
  return s;
}

std::optional<LightLeSample> GoniometricLight::sample_le(const glm::vec2&, const glm::vec2& u_direction,
                                                         const SampledWavelengths& lambda) const {
  if (!(total_flux_ > 0.0)) return std::nullopt;
  const auto& c = table_.c_angles();
  const auto& g = table_.gamma_angles();
  const std::size_t ng = g.size() - 1;
  const double u = std::clamp(static_cast<double>(u_direction.x), 0.0, std::nextafter(1.0, 0.0));
  // cdf_[k] <= u < cdf_[k + 1], so the cell has positive probability.
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin()) - 1;
  const double p_cell = cdf_[k + 1] - cdf_[k];
  const double t = std::clamp((u - cdf_[k]) / p_cell, 0.0, 1.0);
  const std::size_t i = k / ng, j = k % ng;
  const double c_deg = c[i] + t * (c[i + 1] - c[i]);
  const double cos_g = cos_gamma_[j] - static_cast<double>(u_direction.y) * (cos_gamma_[j] - cos_gamma_[j + 1]);
  const double gamma_deg = std::acos(std::clamp(cos_g, -1.0, 1.0)) / kDegree;
  const double solid_angle = (c[i + 1] - c[i]) * kDegree * (cos_gamma_[j] - cos_gamma_[j + 1]);
  const double intensity_cd = table_.intensity(c_deg, gamma_deg);

  LightLeSample s;
  s.origin = position_;
  s.direction = glm::vec3(glm::normalize(rotation_ * c_gamma_direction(c_deg, gamma_deg)));
  s.radiance = shape_.sample(lambda) * static_cast<float>(intensity_cd);
  s.pdf_position = 1.0f;
  s.pdf_direction = static_cast<float>(p_cell / solid_angle);
  s.cos_emission = 1.0f;  // no surface: normal stays zero
  return s;
}

float GoniometricLight::pdf_le_direction(const glm::vec3& w) const {
  if (!(total_flux_ > 0.0)) return 0.0f;
  const auto& c = table_.c_angles();
  const auto& g = table_.gamma_angles();
  const CGamma a = direction_c_gamma(glm::normalize(to_local_ * glm::dvec3(w)));
  if (!(a.gamma_deg >= g.front() && a.gamma_deg <= g.back())) return 0.0f;
  const auto cell = [](const std::vector<double>& v, double x) {
    const std::ptrdiff_t k = (std::upper_bound(v.begin(), v.end(), x) - v.begin()) - 1;
    return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(v.size()) - 2));
  };
  const std::size_t i = cell(c, a.c_deg), j = cell(g, a.gamma_deg);
  const std::size_t k = i * (g.size() - 1) + j;
  const double solid_angle = (c[i + 1] - c[i]) * kDegree * (cos_gamma_[j] - cos_gamma_[j + 1]);
  return static_cast<float>((cdf_[k + 1] - cdf_[k]) / solid_angle);
}

double GoniometricLight::radiant_power() const { return table_.luminous_flux() * shape_integral_; }

std::optional<LightBounds> GoniometricLight::bounds() const {
  return LightBounds{position_, 0.0f, table_.max_intensity() * shape_integral_};
}

LuminousFlux GoniometricLight::luminous_flux() const { return {table_.luminous_flux()}; }

std::string GoniometricLight::describe() const {
  std::ostringstream s;
  s << "goniometric light";
  if (!options_.source.empty()) s << " '" << options_.source << "'";
  s << " at (" << position_.x << ", " << position_.y << ", " << position_.z << "): ";
  if (options_.lamp_lumens)
    s << "lamp lumens " << *options_.lamp_lumens << " lm (file), ";
  else if (!options_.source.empty())
    s << "absolute photometry (no lamp lumens), ";
  s << "luminaire flux " << table_.luminous_flux() << " lm (candela table integral";
  if (options_.tilt_factor) s << ", tilt factor " << *options_.tilt_factor;
  if (options_.flux_lm) s << ", rescaled x" << rescale_ << " to the requested " << *options_.flux_lm << " lm";
  s << "), peak " << table_.max_intensity() << " cd";
  return s.str();
}

}  // namespace candela
