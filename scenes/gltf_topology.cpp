#include "scenes/gltf_topology.h"

#include <stdexcept>

namespace candela {

std::string gltf_mode_name(int mode) {
  static const char* names[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode <= 6 ? names[mode] : std::to_string(mode);
}

bool is_gltf_triangle_mode(int mode) {
  return mode == kGltfTriangles || mode == kGltfTriangleStrip || mode == kGltfTriangleFan;
}

GltfTriangles assemble_gltf_triangles(int mode, const std::vector<std::uint32_t>& v) {
  if (!is_gltf_triangle_mode(mode)) throw std::invalid_argument("primitive mode " + gltf_mode_name(mode) + " has no triangles");
  GltfTriangles out;
  const std::size_t n = v.size();
  if (n == 0) return out;
  if (mode == kGltfTriangles) {
    if (n % 3 != 0)
      throw std::invalid_argument("expected a multiple of 3 vertices for TRIANGLES, got " + std::to_string(n));
    out.indices = v;
    return out;
  }
  if (n < 3)
    throw std::invalid_argument("expected at least 3 vertices for " + gltf_mode_name(mode) + ", got " + std::to_string(n));
  out.indices.reserve(3 * (n - 2));
  for (std::size_t i = 0; i + 2 < n; ++i) {
    const std::size_t odd = i % 2;
    const std::uint32_t a = mode == kGltfTriangleStrip ? v[i] : v[i + 1];
    const std::uint32_t b = mode == kGltfTriangleStrip ? v[i + 1 + odd] : v[i + 2];
    const std::uint32_t c = mode == kGltfTriangleStrip ? v[i + 2 - odd] : v[0];
    if (a == b || b == c || a == c) {
      ++out.dropped;
      continue;
    }
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  return out;
}

}  // namespace candela
