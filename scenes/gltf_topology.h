#pragma once
// The triangles of a glTF 2.0 mesh primitive, by its topology type (glTF 2.0
// section 3.7.2.1), from the primitive's vertex indices in order (its
// indices accessor, or 0 .. count - 1 when it has none). Triangle i is
//
//  * TRIANGLES (4):      (v[3i], v[3i+1], v[3i+2]);
//  * TRIANGLE_STRIP (5): (v[i], v[i + 1 + i%2], v[i + 2 - i%2]): the winding
//    of every other triangle is swapped, so all face the same way;
//  * TRIANGLE_FAN (6):   (v[i+1], v[i+2], v[0]).
//
// Points and lines (modes 0-3) have no triangles.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace candela {

constexpr int kGltfTriangles = 4, kGltfTriangleStrip = 5, kGltfTriangleFan = 6;

// "POINTS" ... "TRIANGLE_FAN" for modes 0-6, else the number.
std::string gltf_mode_name(int mode);
bool is_gltf_triangle_mode(int mode);

struct GltfTriangles {
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise as the file meant
  // Strip and fan triangles that repeat a vertex index (strips are joined
  // that way) are left out and counted here.
  std::size_t dropped = 0;
};

// No vertices give no triangles. Throws std::invalid_argument when the count
// does not fit the mode (TRIANGLES: a multiple of 3; strips and fans: at
// least 3) or the mode has no triangles.
GltfTriangles assemble_gltf_triangles(int mode, const std::vector<std::uint32_t>& vertices);

}  // namespace candela
