#pragma once
// Shared helpers for the geometry tests: a seeded generator of the points
// and directions they need (float, glm). Running statistics for Monte Carlo
// checks are support/test_random.h's MeanEstimator.

#include <cmath>
#include <cstdint>
#include <random>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace candela::testing {

class Rng {
 public:
  explicit Rng(std::uint32_t seed) : engine_(seed) {}
  // Uniform in [0, 1), 24 random bits.
  float uniform() { return static_cast<float>(engine_() >> 8) * 0x1p-24f; }
  double uniform_double() {
    return static_cast<double>(engine_() >> 5) * 0x1p-27 + static_cast<double>(engine_() >> 6) * 0x1p-53;
  }
  glm::vec2 uniform2() { return {uniform(), uniform()}; }
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  // Uniform on the unit sphere.
  glm::vec3 direction() {
    const double z = 1.0 - 2.0 * uniform_double();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = 2.0 * 3.14159265358979323846 * uniform_double();
    return glm::vec3(glm::normalize(glm::dvec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  // Uniform on the hemisphere around unit n (strictly dot > 0).
  glm::vec3 hemisphere(const glm::vec3& n) {
    for (;;) {
      glm::vec3 d = direction();
      const float c = glm::dot(d, n);
      if (c < 0.0f) d = -d;
      if (std::abs(c) > 0.0f) return d;
    }
  }

 private:
  std::mt19937 engine_;
};

}  // namespace candela::testing
