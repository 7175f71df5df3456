#pragma once
// The analytic caustic cases shared by the photon-mapping tests and benchmarks,
// shipped as scenes/analytic/*.json (so `candela measure` reproduces them):
//
//  * spot-in-mirror.json: a spot light of 1000 cd (uniform within a 10 degree
//    cone) at (2, 2.6, 0), aimed at a mirror floor y = 0 so that its reflection
//    reaches a black plate at y = 1 facing down; the probe at the plate's centre
//    sees the mirror image of the source at (2, -2.6, 0): E = I cos(theta) / d^2,
//    d^2 = 2^2 + 3.6^2, cos(theta) = 3.6 / d.
//  * spot-through-slab.json: the same spot light 2 m above a black floor,
//    behind a horizontal glass slab (ior 1.5, no dispersion) 0.3 m thick between
//    y = 0.5 and 0.8. On the axis, a ray leaving the source at a small angle
//    theta meets the floor at theta (D - m t (1 - 1/n)) after m passes through
//    the glass, so E = I sum_k T_k / (D - (2k + 1) t (1 - 1/n))^2 with
//    T_k = (1 - R)^2 R^(2k), R = ((n - 1) / (n + 1))^2 (normal incidence, exact
//    on the axis).

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace candela::test {

// The text of scenes/analytic/<name> in the source tree (source_dir: CANDELA_SOURCE_DIR).
inline std::string analytic_scene(const std::string& source_dir, const std::string& name) {
  std::ifstream in(source_dir + "/scenes/analytic/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline double spot_in_mirror_exact() {
  const double d2 = 4.0 + 3.6 * 3.6;
  return 1000.0 * (3.6 / std::sqrt(d2)) / d2;
}

inline double spot_through_slab_exact() {
  const double n = 1.5, t = 0.3, D = 2.0, R = std::pow((n - 1) / (n + 1), 2);
  double exact = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double shift = (2 * k + 1) * t * (1 - 1 / n);
    exact += 1000.0 * (1 - R) * (1 - R) * std::pow(R, 2 * k) / ((D - shift) * (D - shift));
  }
  return exact;
}

}  // namespace candela::test
