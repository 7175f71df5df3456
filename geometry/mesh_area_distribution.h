#pragma once
// A discrete distribution over the triangles of a mesh, proportional to
// their areas (a CDF table in double precision), for sampling mesh lights.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace candela {

class MeshAreaDistribution {
 public:
  MeshAreaDistribution() = default;
  // Throws std::invalid_argument when the mesh has no triangle of non-zero area.
  explicit MeshAreaDistribution(const TriangleMesh& mesh);

  struct Choice {
    std::uint32_t triangle = 0;
    float remapped_u = 0.0f;  // u rescaled to [0, 1) within the chosen bin
  };
  // The triangle whose CDF bin holds u in [0, 1); empty bins are never chosen.
  Choice sample(float u) const;

  std::size_t size() const { return cdf_.empty() ? 0 : cdf_.size() - 1; }
  double total_area() const { return total_area_; }
  // Probability of choosing the triangle (its area / total area).
  double probability(std::size_t triangle) const { return cdf_[triangle + 1] - cdf_[triangle]; }

 private:
  std::vector<double> cdf_;  // size() + 1 entries, 0 ... 1
  double total_area_ = 0.0;
};

}  // namespace candela
