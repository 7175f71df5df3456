#include "materials/phong.h"

#include <algorithm>
#include <numbers>

#include "materials/glossy_lobe.h"

namespace candela {
namespace {

constexpr const char* kModel = "phong";

}  // namespace

double PhongLobe::value(const glm::dvec3& o, const glm::dvec3& i) const {
  // k_s (R . Θ)^n / (N . Ψ) with Ψ = wi, Θ = wo, R the mirror of Ψ (lecture,
  // "Модель Фонга"); the 1 / (N . Ψ) guarded at grazing incidence.
  return scale * cosine_power(mirror_cosine(i, o), n) / std::max(i.z, kMinIncidentCosine);
}

template class DiffuseGlossyMixture<PhongLobe>;

// The lobe's normalisation: ∫_{H+} (R(wi) . N)^n dwi = ∫ cos^n dω = 2 pi / (n + 1)
// is the glossy albedo seen from wo = N per unit course k_s, and the largest
// over wo (the lobe around R(wo) is only clipped by the horizon elsewhere).
Phong::Phong(Spectrum kd, Spectrum ks, double n, bool normalized)
    : DiffuseGlossyMixture(std::move(kd), std::move(ks), PhongLobe(n, 2.0 * std::numbers::pi / (n + 1.0), normalized)) {
  check_cosine_power_parameters(kModel, this->kd(), this->ks(), n);
}

std::string Phong::describe() const {
  return describe_cosine_power_model(kModel, "original; not reciprocal, not energy conserving", kd(), ks(), lobe());
}

}  // namespace candela
