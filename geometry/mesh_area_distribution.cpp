#include "geometry/mesh_area_distribution.h"

#include <algorithm>
#include <stdexcept>

namespace candela {

MeshAreaDistribution::MeshAreaDistribution(const TriangleMesh& mesh) {
  const std::size_t n = mesh.triangle_count();
  cdf_.resize(n + 1);
  cdf_[0] = 0.0;
  for (std::size_t i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + mesh.triangle_area(i);
  total_area_ = cdf_[n];
  if (!(total_area_ > 0.0)) {
    throw std::invalid_argument("MeshAreaDistribution: the mesh has no area");
  }
  for (double& c : cdf_) c /= total_area_;
  cdf_[n] = 1.0;
}

MeshAreaDistribution::Choice MeshAreaDistribution::sample(float u) const {
  const double x = u;
  // First bin whose upper edge exceeds x; bins of zero width are skipped.
  auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), x);
  if (it == cdf_.end()) --it;
  const auto bin = static_cast<std::size_t>(it - cdf_.begin()) - 1;
  const double width = cdf_[bin + 1] - cdf_[bin];
  double remapped = width > 0.0 ? (x - cdf_[bin]) / width : 0.0;
  remapped = std::clamp(remapped, 0.0, 1.0);
  float r = static_cast<float>(remapped);
  if (r >= 1.0f) r = 0x1.fffffep-1f;
  return {static_cast<std::uint32_t>(bin), r};
}

}  // namespace candela
