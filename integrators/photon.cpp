#include "integrators/photon.h"

#include <algorithm>

namespace candela {

template <int Levels>
std::uint32_t encode_octahedral(const glm::vec3& v) {
  // Onto the octahedron |x| + |y| + |z| = 1, then the lower half folded outward.
  const float l1 = std::abs(v.x) + std::abs(v.y) + std::abs(v.z);
  float u = v.x / l1, w = v.y / l1;
  if (v.z < 0.0f) {
    const float fu = std::copysign(1.0f - std::abs(w), u);
    w = std::copysign(1.0f - std::abs(u), w);
    u = fu;
  }
  // Grid coordinates in [0, Levels - 1]; of the up to four surrounding points keep
  // the one whose direction is nearest the input (largest cosine).
  constexpr int kLast = Levels - 1;
  constexpr float kScale = 0.5f * static_cast<float>(kLast);
  const float gu = std::clamp((u + 1.0f) * kScale, 0.0f, static_cast<float>(kLast));
  const float gw = std::clamp((w + 1.0f) * kScale, 0.0f, static_cast<float>(kLast));
  const int iu = std::min(static_cast<int>(gu), kLast - 1), iw = std::min(static_cast<int>(gw), kLast - 1);
  const glm::vec3 n = v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  std::uint32_t best = 0;
  float best_cos = -2.0f;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const auto code = static_cast<std::uint32_t>((iu + a) * Levels + (iw + b));
      const glm::vec3 d = decode_octahedral<Levels>(code);
      const float c = d.x * n.x + d.y * n.y + d.z * n.z;
      if (c > best_cos) {
        best_cos = c;
        best = code;
      }
    }
  }
  return best;
}

template std::uint32_t encode_octahedral<kOctahedral15Levels>(const glm::vec3&);
template std::uint32_t encode_octahedral<kOctahedral14Levels>(const glm::vec3&);

}  // namespace candela
