#pragma once
// A conductor (metal) reflecting with the exact Fresnel reflectance of its
// complex index of refraction eta + i k (see fresnel.h), either smooth (a
// delta reflection about the normal) or rough (microfacet reflection, the
// Cook-Torrance model without a base, see cook_torrance.h). Reflects on both
// sides. Named measured metals: metal_ior() in metal_data.h.

#include <optional>

#include "materials/bsdf.h"
#include "materials/cook_torrance.h"
#include "materials/index_of_refraction.h"
#include "materials/microfacet_distribution.h"

namespace candela {

class Conductor final : public Bsdf {
 public:
  // Smooth. Throws std::invalid_argument (naming "conductor" and eta or k)
  // unless eta > 0 and k >= 0 are finite over the transported range.
  explicit Conductor(ComplexIor ior);
  // Rough, alpha in (0, 1] (see microfacet_distribution.h).
  Conductor(ComplexIor ior, MicrofacetType type, float alpha);

  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  bool is_specular() const override { return !rough_.has_value(); }
  std::string describe() const override;

 private:
  ComplexIor ior_;
  std::optional<CookTorrance> rough_;
};

}  // namespace candela
