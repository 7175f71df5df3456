#pragma once
// A pinhole perspective camera: position, look-at point, up vector, vertical
// field of view (degrees) and resolution. Pixel (0, 0) is the top-left.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace candela {

struct CameraRay {
  glm::vec3 origin;
  glm::vec3 direction;  // unit
};

class PerspectiveCamera {
 public:
  // Throws std::invalid_argument for a degenerate setup (look_at == position,
  // up parallel to the view direction, fov outside (0, 180), empty resolution).
  PerspectiveCamera(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float vertical_fov_deg, int width,
                    int height);

  // A ray through film position (x, y) in pixels (continuous; x + 0.5 is a pixel centre).
  CameraRay generate_ray(const glm::vec2& film) const;
  // The film position a world direction from the camera projects to (for tests); false if behind.
  bool project(const glm::vec3& direction, glm::vec2& film) const;

  int width() const { return width_; }
  int height() const { return height_; }
  const glm::vec3& position() const { return position_; }

 private:
  glm::vec3 position_, forward_, right_, up_;
  float tan_half_fov_;
  int width_, height_;
};

}  // namespace candela
