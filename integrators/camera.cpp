#include "integrators/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <stdexcept>

namespace candela {

PerspectiveCamera::PerspectiveCamera(glm::vec3 position, glm::vec3 look_at, glm::vec3 up, float fov, int width,
                                     int height)
    : position_(position), width_(width), height_(height) {
  const glm::vec3 f = look_at - position;
  if (!(glm::length(f) > 0.0f)) throw std::invalid_argument("camera: look_at equals position");
  forward_ = glm::normalize(f);
  const glm::vec3 r = glm::cross(forward_, up);
  if (!(glm::length(r) > 1e-6f * glm::length(up))) throw std::invalid_argument("camera: up is parallel to the view direction");
  right_ = glm::normalize(r);
  up_ = glm::cross(right_, forward_);
  if (!(fov > 0.0f && fov < 180.0f)) throw std::invalid_argument("camera: fov must be in (0, 180) degrees");
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera: resolution must be positive");
  tan_half_fov_ = std::tan(0.5f * fov * std::numbers::pi_v<float> / 180.0f);
}

CameraRay PerspectiveCamera::generate_ray(const glm::vec2& film) const {
  const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  const float sx = (2.0f * film.x / static_cast<float>(width_) - 1.0f) * tan_half_fov_ * aspect;
  const float sy = (1.0f - 2.0f * film.y / static_cast<float>(height_)) * tan_half_fov_;
  return {position_, glm::normalize(forward_ + sx * right_ + sy * up_)};
}

bool PerspectiveCamera::project(const glm::vec3& d, glm::vec2& film) const {
  const float z = glm::dot(d, forward_);
  if (!(z > 0.0f)) return false;
  const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  const float sx = glm::dot(d, right_) / z / (tan_half_fov_ * aspect);
  const float sy = glm::dot(d, up_) / z / tan_half_fov_;
  film = {(sx + 1.0f) * 0.5f * static_cast<float>(width_), (1.0f - sy) * 0.5f * static_cast<float>(height_)};
  return true;
}

}  // namespace candela
