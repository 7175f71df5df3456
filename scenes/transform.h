#pragma once
// The scene format's placement of imported geometry:
//
//   "transform": {"translate": [x, y, z], "rotate": [rx, ry, rz], "scale": s | [sx, sy, sz]}
//
// every key optional. A point p goes to T R S p: scaled first, then rotated,
// then translated. rotate holds angles in degrees about the fixed X, Y and Z
// axes, applied in that order (X first): R = Rz(rz) Ry(ry) Rx(rx), each
// counter-clockwise looking down its axis toward the origin (right-handed).

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scenes/json_reader.h"

namespace candela {

// T R S for the given translation, XYZ Euler angles (degrees) and scale.
glm::dmat4 compose_transform(const glm::dvec3& translate, const glm::dvec3& rotate_deg, const glm::dvec3& scale);

// Reads the object above; throws SceneError (key path, what was expected)
// for unknown keys, wrong shapes or a zero scale component.
glm::dmat4 parse_transform(JsonObject o);

// The point and the (unnormalised) normal under m; normals use the inverse
// transpose of m's upper 3x3.
glm::dvec3 transform_point(const glm::dmat4& m, const glm::dvec3& p);
glm::dvec3 transform_direction(const glm::dmat4& m, const glm::dvec3& v);
glm::dmat3 normal_matrix(const glm::dmat4& m);

}  // namespace candela
