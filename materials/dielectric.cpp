#include "materials/dielectric.h"

#include <cmath>

#include "materials/fresnel.h"

namespace candela {

Dielectric::Dielectric(IndexOfRefraction ior) : ior_(std::move(ior)) {}

std::optional<BsdfSample> Dielectric::sample(const glm::vec3& wo, float u_lobe, const glm::vec2&,
                                             SampledWavelengths& lambda) const {
  return sample_mode(wo, u_lobe, lambda, true);
}

std::optional<BsdfSample> Dielectric::sample_importance(const glm::vec3& wo, float u_lobe, const glm::vec2&,
                                                        SampledWavelengths& lambda) const {
  return sample_mode(wo, u_lobe, lambda, false);
}

std::optional<BsdfSample> Dielectric::sample_mode(const glm::vec3& wo, float u_lobe, SampledWavelengths& lambda,
                                                  bool radiance) const {
  const float cos_o = wo.z;
  if (cos_o == 0.0f) return std::nullopt;
  const bool dispersive = ior_.dispersive();
  if (dispersive) lambda.terminate_secondary();
  const float eta = static_cast<float>(ior_(lambda[0]));  // the hero's (or the constant) index
  const float fr = fresnel_dielectric(cos_o, eta);

  BsdfSample s;
  s.delta = true;
  s.wavelength_dependent = dispersive;
  if (u_lobe < fr) {
    // Reflection with probability F: wi = wo mirrored about the normal, weight F / F = 1.
    s.wi = {-wo.x, -wo.y, wo.z};
    s.pdf = fr;
    s.f = SampledSpectrum(fr / std::abs(cos_o));
    return s;
  }
  // Refraction with probability 1 - F. Relative index eta' of wi's side over
  // wo's side, and Snell's law in vector form: wi = -wo / eta' + (cos_o / eta' - cos_t) n,
  // n the normal on wo's side (pbrt-v4, section 9.3, Refract()).
  const float etap = cos_o > 0.0f ? eta : 1.0f / eta;
  const float c = std::abs(cos_o);
  const float sin2_t = (1.0f - c * c) / (etap * etap);
  if (sin2_t >= 1.0f) return std::nullopt;  // total internal reflection (F = 1, not reached)
  const float cos_t = std::sqrt(1.0f - sin2_t);
  const float nz = cos_o > 0.0f ? 1.0f : -1.0f;
  s.wi = glm::vec3(-wo.x / etap, -wo.y / etap, -wo.z / etap + (c / etap - cos_t) * nz);
  s.pdf = 1.0f - fr;
  // f = (1 - F) / |cos_t| per delta, divided by eta'^2 for radiance (pbrt-v4, section 9.5.2).
  float ft = (1.0f - fr) / cos_t;
  if (radiance) ft /= etap * etap;
  s.f = SampledSpectrum(ft);
  s.eta = etap;
  if (!(s.pdf > 0.0f)) return std::nullopt;
  return s;
}

std::string Dielectric::describe() const { return "dielectric (" + ior_.describe() + ")"; }

}  // namespace candela
