#include "materials/modified_phong.h"

#include <numbers>

#include "materials/glossy_lobe.h"

namespace candela {
namespace {

constexpr const char* kModel = "modified_phong";

}  // namespace

double ModifiedPhongLobe::value(const glm::dvec3& o, const glm::dvec3& i) const {
  // k_s cos^n(Ψ, Θ_s) (lecture, "Вторичное освещение - 6"), k_s = scale ks.
  return scale * cosine_power(mirror_cosine(o, i), n);
}

template class DiffuseGlossyMixture<ModifiedPhongLobe>;

// The lobe's normalisation, the glossy albedo at normal incidence per unit
// k_s: ∫ cos^n cos dω = 2 pi / (n + 2) (the course's q2 = 2 pi k_s / (n + 2)).
ModifiedPhong::ModifiedPhong(Spectrum kd, Spectrum ks, double n, bool normalized)
    : DiffuseGlossyMixture(std::move(kd), std::move(ks),
                           ModifiedPhongLobe(n, 2.0 * std::numbers::pi / (n + 2.0), normalized)) {
  check_cosine_power_parameters(kModel, this->kd(), this->ks(), n);
  if (normalized) check_energy(kModel, "kd + ks", this->kd(), this->ks());
}

std::string ModifiedPhong::describe() const {
  return describe_cosine_power_model(
      kModel, std::string("reciprocal, ") + (lobe().normalized ? "energy conserving" : "raw: energy not checked"),
      kd(), ks(), lobe());
}

}  // namespace candela
