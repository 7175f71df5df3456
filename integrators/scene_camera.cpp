#include "integrators/scene_camera.h"

namespace candela {

Camera scene_camera(const CameraDescription& c) {
  const Camera camera = c.orthographic ? Camera::orthographic(c.position, c.look_at, c.up, c.view_height, c.width, c.height)
                                       : Camera(c.position, c.look_at, c.up, c.fov_deg, c.width, c.height);
  return camera.clipped(c.clip_near, c.clip_far);
}

}  // namespace candela
