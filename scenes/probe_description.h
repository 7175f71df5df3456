#pragma once
// Virtual sensors of a scene (the "probes" key): they measure, they are not
// geometry and cast no shadow.

#include <glm/vec3.hpp>
#include <optional>
#include <string>

namespace candela {

struct ProbeDescription {
  enum class Kind { illuminance, luminance, illuminance_grid } kind = Kind::illuminance;
  std::string name;
  glm::vec3 position{0.0f};    // illuminance, luminance
  glm::vec3 normal{0.0f, 1.0f, 0.0f};     // illuminance, grid: unit
  glm::vec3 direction{0.0f, 0.0f, -1.0f}; // luminance: unit, the viewing direction
  float aperture_deg = 0.5f;   // luminance: cone half-angle
  bool scotopic = false;       // also report scotopic values
  glm::vec3 corner{0.0f}, edge1{1.0f, 0.0f, 0.0f}, edge2{0.0f, 0.0f, 1.0f};  // grid
  int counts[2] = {1, 1};      // grid cells along edge1, edge2
  // The value the probe should read, in its unit (lx or cd/m2): an exact or published figure that
  // `candela measure` and `candela converge` compare their estimates with (a grid: every point).
  std::optional<double> reference;
  std::string reference_source;  // where the reference comes from (free text; empty when not given)
  std::string key_path;
};

}  // namespace candela
