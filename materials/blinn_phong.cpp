#include "materials/blinn_phong.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "materials/glossy_lobe.h"

namespace candela {
namespace {

constexpr const char* kModel = "blinn_phong";

// The lobe's normalisation: ∫_{H+} (N . H)^n dwi at wo = N is
// 8 pi (1 - 2^{-(n+2)/2}) / (n + 2) (derivation in the header).
double albedo_per_course_ks(double n) {
  return 8.0 * std::numbers::pi * -std::expm1(-0.5 * (n + 2.0) * std::numbers::ln2) / (n + 2.0);
}

}  // namespace

double BlinnPhongLobe::value(const glm::dvec3& o, const glm::dvec3& i) const {
  // k_s (N . H)^n / (N . Ψ) with Ψ = wi (lecture, "Модель Блинна-Фонга"); the
  // 1 / (N . Ψ) guarded at grazing incidence.
  const glm::dvec3 h = glm::normalize(o + i);
  return scale * cosine_power(h.z, n) / std::max(i.z, kMinIncidentCosine);
}

template class DiffuseGlossyMixture<BlinnPhongLobe>;

BlinnPhong::BlinnPhong(Spectrum kd, Spectrum ks, double n, bool normalized)
    : DiffuseGlossyMixture(std::move(kd), std::move(ks), BlinnPhongLobe(n, albedo_per_course_ks(n), normalized)) {
  check_cosine_power_parameters(kModel, this->kd(), this->ks(), n);
}

std::string BlinnPhong::describe() const {
  return describe_cosine_power_model(kModel, "original; not reciprocal, not energy conserving", kd(), ks(), lobe());
}

}  // namespace candela
