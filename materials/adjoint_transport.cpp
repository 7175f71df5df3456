#include "materials/adjoint_transport.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace candela {
namespace {

// ns on ng's side (only the relative orientation matters, adjoint_transport.h).
glm::vec3 aligned_shading_normal(const glm::vec3& ng, const glm::vec3& ns) {
  return glm::dot(ns, ng) < 0.0f ? -ns : ns;
}

}  // namespace

bool on_consistent_side(const glm::vec3& w, const glm::vec3& ng, const glm::vec3& ns) {
  const glm::vec3 n = aligned_shading_normal(ng, ns);
  // In double: the product of two tiny float cosines must not underflow to 0.
  return static_cast<double>(glm::dot(w, ng)) * static_cast<double>(glm::dot(w, n)) > 0.0;
}

float shading_normal_correction(const glm::vec3& wo_world, const glm::vec3& wi_world, const glm::vec3& ng,
                                const glm::vec3& ns) {
  const glm::vec3 n = aligned_shading_normal(ng, ns);
  const double o_g = glm::dot(wo_world, ng), o_s = glm::dot(wo_world, n);
  const double i_g = glm::dot(wi_world, ng), i_s = glm::dot(wi_world, n);
  // A leak (the two surfaces disagree on a direction's side) or a direction
  // in a tangent plane: absorbed. Also rejects NaN.
  if (!(o_g * o_s > 0.0) || !(i_g * i_s > 0.0)) return 0.0f;
  // Written so that ns == ng gives exactly 1: numerator and denominator are
  // then the same product of the same doubles.
  const double c = (std::abs(o_s) * std::abs(i_g)) / (std::abs(o_g) * std::abs(i_s));
  constexpr double kMax = std::numeric_limits<float>::max();
  return c < kMax ? static_cast<float>(c) : std::numeric_limits<float>::max();
}

SampledSpectrum particle_scattering_weight(const BsdfSample& s, const glm::vec3& wo_world,
                                           const glm::vec3& wi_world, const glm::vec3& ng, const glm::vec3& ns) {
  if (!(s.pdf > 0.0f)) return SampledSpectrum(0.0f);
  const float c = shading_normal_correction(wo_world, wi_world, ng, ns);
  if (c == 0.0f) return SampledSpectrum(0.0f);
  return s.weight() * c;
}

}  // namespace candela
