#pragma once
// Orthonormal frames for shading: tangent, bitangent, normal (right-handed,
// tangent x bitangent = normal). Built with the branchless basis of Duff et al.,
// "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017: no singular
// direction (unlike Frisvad 2012 near n = -z); the basis only jumps where n.z
// changes sign.

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace candela {

// The two unit vectors completing unit n to a right-handed orthonormal basis
// (b1 x b2 = n). For glm::vec3 and glm::dvec3.
template <class Vec>
void orthonormal_basis(const Vec& n, Vec& b1, Vec& b2) {
  using T = typename Vec::value_type;
  const T sign = std::copysign(T(1), n.z);
  const T a = T(-1) / (sign + n.z);
  const T b = n.x * n.y * a;
  b1 = Vec(T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = Vec(b, sign + n.y * n.y * a, -n.y);
}

// True when v is finite and not (numerically) zero, so normalize(v) is usable.
bool is_usable_direction(const glm::vec3& v);

// The shading normal to use: normalize(shading) when usable, otherwise the
// geometric normal (normalized), otherwise +z. Never NaN.
glm::vec3 usable_shading_normal(const glm::vec3& shading, const glm::vec3& geometric);

struct Frame {
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};
  glm::vec3 bitangent{0.0f, 1.0f, 0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};

  // From a unit normal (Duff et al.). The tangent is arbitrary but
  // deterministic and continuous in n (except across the n.z sign change).
  static Frame from_normal(const glm::vec3& unit_normal);
  // From a unit normal and a preferred tangent: the tangent is made
  // orthogonal (Gram-Schmidt); if it is zero, NaN or parallel to the normal
  // the frame falls back to from_normal.
  static Frame from_normal_tangent(const glm::vec3& unit_normal, const glm::vec3& tangent);
  // A shading frame that survives bad data: the shading normal falls back to
  // the geometric normal when NaN/zero/infinite (usable_shading_normal), and
  // the tangent as in from_normal_tangent.
  static Frame from_shading(const glm::vec3& shading_normal, const glm::vec3& geometric_normal,
                            const glm::vec3& tangent);

  glm::vec3 to_local(const glm::vec3& v) const {
    return {glm::dot(v, tangent), glm::dot(v, bitangent), glm::dot(v, normal)};
  }
  glm::vec3 to_world(const glm::vec3& v) const {
    return v.x * tangent + v.y * bitangent + v.z * normal;
  }
};

}  // namespace candela
