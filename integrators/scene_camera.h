#pragma once
// The Camera a scene's camera description asks for (perspective or orthographic), at its resolution.

#include "integrators/camera.h"
#include "scenes/scene_description.h"

namespace candela {

// Throws std::invalid_argument as the Camera constructors do (the scene loader rejects these cases first, naming
// the key).
Camera scene_camera(const CameraDescription& c);

}  // namespace candela
