#pragma once
// The camera: a pinhole perspective projection (vertical field of view in degrees) or an orthographic one
// (vertical extent of the view in metres: plans and elevations), both placed by position, look-at point and up
// vector, at a resolution. Pixel (0, 0) is the top-left. Rays start at the camera's position (perspective) or on
// the plane through it facing the view direction (orthographic). Optional clipping planes at distances near and
// far along the view direction limit what camera rays see (tmin and tmax): geometry before near is cut away, as
// in a section view; it still casts shadows and reflects light, since only the camera rays are clipped.

#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geometry/ray.h"

namespace candela {

struct CameraRay {
  glm::vec3 origin;
  glm::vec3 direction;  // unit
  float tmin = 0.0f, tmax = std::numeric_limits<float>::infinity();  // the clipping planes along this ray

  Ray ray() const { return Ray{origin, direction, tmin, tmax}; }
};

enum class Projection { perspective, orthographic };

class Camera {
 public:
  // A perspective camera. Throws std::invalid_argument for a degenerate setup (look_at == position, up parallel to
  // the view direction, fov outside (0, 180), empty resolution).
  Camera(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float vertical_fov_deg, int width, int height);
  // An orthographic camera whose view is view_height metres high (and view_height * width / height wide), centred
  // on the line through position along the view direction. Throws as above, and for view_height not finite and > 0.
  static Camera orthographic(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float view_height, int width,
                             int height);
  // This camera with clipping planes near and far metres along the view direction from its position. Throws
  // std::invalid_argument unless 0 <= near < far, near finite (far may be infinite).
  Camera clipped(float near, float far) const;

  // A ray through film position (x, y) in pixels (continuous; x + 0.5 is a pixel centre). Inline: once per sample.
  CameraRay generate_ray(const glm::vec2& film) const {
    const float sx = (2.0f * film.x / static_cast<float>(width_) - 1.0f) * half_height_ * aspect_;
    const float sy = (1.0f - 2.0f * film.y / static_cast<float>(height_)) * half_height_;
    CameraRay r = projection_ == Projection::orthographic
                      ? CameraRay{position_ + sx * right_ + sy * up_, forward_}
                      : CameraRay{position_, glm::normalize(forward_ + sx * right_ + sy * up_)};
    if (clipped_) {
      const float c = glm::dot(r.direction, forward_);  // > 0: within the field of view
      r.tmin = near_ / c, r.tmax = far_ / c;
    }
    return r;
  }
  // The film position a world point projects to (for overlays and tests); false if it is behind the camera or
  // outside its clipping planes.
  bool project(const glm::vec3& point, glm::vec2& film) const;

  Projection projection() const { return projection_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const glm::vec3& position() const { return position_; }
  // Orthographic: the width and height of one pixel's footprint in metres (square pixels: view_height / height).
  float pixel_size() const { return 2.0f * half_height_ / static_cast<float>(height_); }

 private:
  Camera(Projection projection, glm::vec3 position, glm::vec3 look_at, glm::vec3 up, int width, int height);

  Projection projection_;
  glm::vec3 position_, forward_, right_, up_;
  // Half the view's height: in metres (orthographic), or at unit distance (perspective: tan(fov / 2)).
  float half_height_ = 0.0f;
  float aspect_;  // width / height
  bool clipped_ = false;
  float near_ = 0.0f, far_ = std::numeric_limits<float>::infinity();
  int width_, height_;
};

}  // namespace candela
