#include "integrators/shadow_photon_hint.h"

#include <glm/geometric.hpp>
#include <vector>

namespace candela {

std::optional<bool> ShadowPhotonHint::visible(const glm::vec3& p, const glm::vec3& n, std::size_t light_index) const {
  std::vector<PhotonNeighbour> nb;
  nb.reserve(static_cast<std::size_t>(k_));
  tree_.knn(p, static_cast<std::size_t>(k_), max_radius_, nb);
  int lit = 0, shadowed = 0;
  const float index = static_cast<float>(light_index);
  for (const PhotonNeighbour& q : nb) {
    const Photon& ph = tree_[q.index];
    if (ph.power[0] != index || glm::dot(ph.normal(), n) < 0.9f) continue;
    ++(ph.power[1] > 0.5f ? lit : shadowed);
  }
  if (lit >= min_agreeing_ && shadowed == 0) return true;
  if (shadowed >= min_agreeing_ && lit == 0) return false;
  return std::nullopt;
}

}  // namespace candela
