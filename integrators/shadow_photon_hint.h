#pragma once
// The lecture's shadow photons as a visibility hint for next-event estimation
// (Jensen 1995): among the k photons of the shadow map nearest to the shaded
// point that passed the normal test and came from the light in question, if
// all are illumination photons the light is taken as visible without a shadow
// ray, if all are shadow photons as hidden; otherwise (a penumbra, a shadow
// edge, too few photons) the shadow ray is cast.
//
// An approximation: a small occluder between photons, or a shadow edge
// narrower than the photons' spacing, is missed. It is off by default
// (PhotonMapSettings::shadow_photons); what it saves, and the error it makes on
// the Cornell box, is measured in tests/integrators/shadow_photon_hint_test.cpp.

#include "integrators/next_event.h"
#include "integrators/photon_kd_tree.h"

namespace candela {

class ShadowPhotonHint final : public VisibilityHint {
 public:
  // tree: the shadow map (PhotonMapKind::shadow); at least min_agreeing photons must agree.
  ShadowPhotonHint(const PhotonKdTree& tree, int k, float max_radius, int min_agreeing = 8)
      : tree_(tree), k_(k), max_radius_(max_radius), min_agreeing_(min_agreeing) {}

  std::optional<bool> visible(const glm::vec3& p, const glm::vec3& n, std::size_t light_index) const override;

 private:
  const PhotonKdTree& tree_;
  int k_;
  float max_radius_;
  int min_agreeing_;
};

}  // namespace candela
