#pragma once
// The points a list of probes measures at: one per illuminance or luminance
// probe, one per cell centre of an illuminance grid (row-major along edge1,
// then edge2). Shared by every integrator's probe loop.

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "scenes/probe_description.h"
#include "scenes/scene.h"

namespace candela {

struct ProbeRun;

struct ProbePoint {
  std::size_t probe = 0, index = 0;  // which probe, which of its points
  glm::vec3 position{0.0f}, normal{0.0f}, direction{0.0f};
  float aperture = 0.0f;  // radians
  bool luminance = false;
};

// True if p lies on a surface facing n: a short ray from just above p back along -n meets one at p (an
// illuminance probe there measures the light arriving at that surface).
bool probe_on_surface(const Scene& scene, const glm::vec3& p, const glm::vec3& n);

// For each point: 1 if it is an illuminance probe on a surface (probe_on_surface), else 0.
std::vector<char> surface_probe_flags(const Scene& scene, const std::vector<ProbePoint>& points);

// The points, and run.probes laid out to receive their results.
std::vector<ProbePoint> enumerate_probe_points(const std::vector<ProbeDescription>& probes, ProbeRun& run);

}  // namespace candela
