#pragma once
// What the estimators count of their rays, and the instrumentation hook that
// sees each one (benchmarks compare with Embree's raw rate for the same rays).

#include <cstdint>

#include "geometry/ray.h"

namespace candela {

// The rays a path casts: the camera ray, one ray per bounce, one shadow ray
// per next-event estimate that reaches the occlusion test.
enum class RayKind : std::uint8_t { camera, bounce, shadow };

struct RayCounts {
  std::uint64_t camera = 0, bounce = 0, shadow = 0;
  // Next-event estimates whose visibility came from a hint (shadow photons) instead of a shadow ray.
  std::uint64_t shadow_skipped = 0;
  std::uint64_t total() const { return camera + bounce + shadow; }
  RayCounts& operator+=(const RayCounts& o) {
    camera += o.camera, bounce += o.bounce, shadow += o.shadow, shadow_skipped += o.shadow_skipped;
    return *this;
  }
};

// Instrumentation (benchmarks): sees every ray the tracer casts, in order.
// Camera and bounce rays are nearest-hit queries over [tmin, tmax], shadow
// rays occlusion queries over [tmin, tmax]. Called from the rendering
// threads: an implementation shared between threads must be thread-safe.
class RayObserver {
 public:
  virtual ~RayObserver() = default;
  virtual void cast(RayKind kind, const Ray& ray) = 0;
};

}  // namespace candela
