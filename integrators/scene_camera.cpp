#include "integrators/scene_camera.h"

namespace candela {

Camera scene_camera(const CameraDescription& c) {
  if (c.orthographic) return Camera::orthographic(c.position, c.look_at, c.up, c.view_height, c.width, c.height);
  return Camera(c.position, c.look_at, c.up, c.fov_deg, c.width, c.height);
}

}  // namespace candela
