#include "scenes/transform.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace candela {

glm::dmat4 compose_transform(const glm::dvec3& translate, const glm::dvec3& rotate_deg, const glm::dvec3& scale) {
  const double k = std::numbers::pi / 180.0;
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
  m = glm::rotate(m, rotate_deg.z * k, glm::dvec3(0.0, 0.0, 1.0));
  m = glm::rotate(m, rotate_deg.y * k, glm::dvec3(0.0, 1.0, 0.0));
  m = glm::rotate(m, rotate_deg.x * k, glm::dvec3(1.0, 0.0, 0.0));
  return glm::scale(m, scale);
}

glm::dmat4 parse_transform(JsonObject o) {
  const glm::dvec3 translate = o.vec3_or("translate", glm::vec3(0.0f));
  const glm::dvec3 rotate = o.vec3_or("rotate", glm::vec3(0.0f));
  glm::dvec3 scale(1.0);
  if (auto s = o.optional_raw("scale")) {
    if (s->is_number()) {
      scale = glm::dvec3(json_number(*s, o.key_path("scale"), o.file(), {}));
    } else {
      const auto v = o.numbers("scale");
      if (v.size() != 3) o.fail("scale", "a number or an array of 3 numbers");
      scale = glm::dvec3(v[0], v[1], v[2]);
    }
    if (scale.x == 0.0 || scale.y == 0.0 || scale.z == 0.0) o.fail("scale", "non-zero scale factors");
  }
  o.finish();
  return compose_transform(translate, rotate, scale);
}

glm::dvec3 transform_point(const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

glm::dvec3 transform_direction(const glm::dmat4& m, const glm::dvec3& v) { return glm::dmat3(m) * v; }

glm::dmat3 normal_matrix(const glm::dmat4& m) { return glm::transpose(glm::inverse(glm::dmat3(m))); }

}  // namespace candela
