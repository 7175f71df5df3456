#include "materials/modified_blinn_phong.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "materials/glossy_lobe.h"

namespace candela {
namespace {

constexpr const char* kModel = "modified_blinn_phong";

// 1 - 2^{-k/2} without cancellation.
double one_minus_pow2(double k) { return -std::expm1(-0.5 * k * std::numbers::ln2); }

}  // namespace

double ModifiedBlinnPhong::normal_incidence_albedo(double n) {
  // A(n) = 8 pi [2 (1 - 2^{-(n+4)/2}) / (n + 4) - (1 - 2^{-(n+2)/2}) / (n + 2)] (derivation in the header).
  return 8.0 * std::numbers::pi * (2.0 * one_minus_pow2(n + 4.0) / (n + 4.0) - one_minus_pow2(n + 2.0) / (n + 2.0));
}

double ModifiedBlinnPhongLobe::value(const glm::dvec3& o, const glm::dvec3& i) const {
  // k_s (N . H)^n (lecture, "Модифицированная модель Блинна-Фонга"), k_s = scale ks.
  const glm::dvec3 h = glm::normalize(o + i);
  return scale * cosine_power(h.z, n);
}

template class DiffuseGlossyMixture<ModifiedBlinnPhongLobe>;

ModifiedBlinnPhong::ModifiedBlinnPhong(Spectrum kd, Spectrum ks, double n, bool normalized)
    : DiffuseGlossyMixture(std::move(kd), std::move(ks),
                           ModifiedBlinnPhongLobe(n, normal_incidence_albedo(n), normalized)) {
  check_cosine_power_parameters(kModel, this->kd(), this->ks(), n);
  if (normalized) check_energy(kModel, "kd + ks", this->kd(), this->ks());
}

std::string ModifiedBlinnPhong::describe() const {
  return describe_cosine_power_model(
      kModel, std::string("reciprocal, ") + (lobe().normalized ? "energy conserving" : "raw: energy not checked"),
      kd(), ks(), lobe());
}

}  // namespace candela
