#include "integrators/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>

namespace candela {

Camera::Camera(Projection projection, glm::vec3 position, glm::vec3 look_at, glm::vec3 up, int width, int height)
    : projection_(projection),
      position_(position),
      aspect_(static_cast<float>(width) / static_cast<float>(height)),
      width_(width),
      height_(height) {
  const glm::vec3 f = look_at - position;
  if (!(glm::length(f) > 0.0f)) throw std::invalid_argument("camera: look_at equals position");
  forward_ = glm::normalize(f);
  const glm::vec3 r = glm::cross(forward_, up);
  if (!(glm::length(r) > 1e-6f * glm::length(up))) throw std::invalid_argument("camera: up is parallel to the view direction");
  right_ = glm::normalize(r);
  up_ = glm::cross(right_, forward_);
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera: resolution must be positive");
}

Camera::Camera(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float fov, int width, int height)
    : Camera(Projection::perspective, position, look_at, up, width, height) {
  if (!(fov > 0.0f && fov < 180.0f)) throw std::invalid_argument("camera: fov must be in (0, 180) degrees");
  half_height_ = std::tan(0.5f * fov * std::numbers::pi_v<float> / 180.0f);
}

Camera Camera::orthographic(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float view_height, int width,
                            int height) {
  Camera c(Projection::orthographic, position, look_at, up, width, height);
  if (!(std::isfinite(view_height) && view_height > 0.0f))
    throw std::invalid_argument("camera: view_height must be a finite length > 0");
  c.half_height_ = 0.5f * view_height;
  return c;
}

Camera Camera::clipped(float near, float far) const {
  if (!(std::isfinite(near) && near >= 0.0f && far > near))
    throw std::invalid_argument("camera: clipping planes need 0 <= near < far (near finite)");
  Camera c = *this;
  c.clipped_ = near > 0.0f || std::isfinite(far);
  c.near_ = near, c.far_ = far;
  return c;
}

bool Camera::project(const glm::vec3& point, glm::vec2& film) const {
  const glm::vec3 d = point - position_;
  const float z = glm::dot(d, forward_);
  if (!(z > 0.0f) || z < near_ || z > far_) return false;
  // The film's half extents at the point's depth, in metres.
  const float depth = projection_ == Projection::orthographic ? 1.0f : z;
  const float sx = glm::dot(d, right_) / (depth * half_height_ * aspect_);
  const float sy = glm::dot(d, up_) / (depth * half_height_);
  film = {(sx + 1.0f) * 0.5f * static_cast<float>(width_), (1.0f - sy) * 0.5f * static_cast<float>(height_)};
  return true;
}

}  // namespace candela
