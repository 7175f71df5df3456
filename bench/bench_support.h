#pragma once
// The benchmarks' common setup: the built-in Cornell box at 512x512, max
// depth 5, the tracer's rays recorded through a RayObserver and replayed
// through rtcIntersect1 / rtcOccluded1 exactly as GeometryScene casts them.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "integrators/camera.h"
#include "integrators/path_tracer.h"
#include "integrators/renderer.h"
#include "scenes/scene.h"
#include "scenes/scene_description.h"

namespace candela::bench {

inline constexpr int kSize = 512;
inline constexpr int kMaxDepth = 5;
inline constexpr int kSpp = 1;  // per render (one pass over the image)
inline constexpr std::uint64_t kSeed = 0;

struct CornellBox {
  SceneDescription description;
  std::unique_ptr<Scene> scene;
  Camera camera;
};

// Built once (thread-safe), then read-only.
const CornellBox& cornell_box();
// Any scene file prepared the same way: its camera at kSize pixels wide (the height from its aspect ratio).
CornellBox load_bench_scene(const std::string& file);
// The Cornell box with a white sphere of 2 x segments x segments/2 triangles (a UV sphere, radius 0.12 m, in the
// middle of the room) added: the same shading work per vertex against a heavier traversal.
CornellBox cornell_box_with_mesh_sphere(int segments);

// kSpp samples per pixel, kMaxDepth, kSeed; threads 0 means all cores.
RenderSettingsResolved bench_settings(int threads);

struct RecordedRay {
  Ray ray;
  RayKind kind;
};

struct Recording {
  std::vector<RecordedRay> rays;  // in the order each thread cast them, tile by tile
  RayCounts counts;               // as the renderer counted them
};

// The rays of one render with bench_settings (the same set whatever the thread count).
Recording record_rays();  // of the Cornell box
// The rays of one render of box with settings (its max depth and sampler; one pass).
Recording record_rays(const CornellBox& box, const RenderSettingsResolved& settings);

// One query set up as GeometryScene::intersect / occluded do; 1 for a hit.
unsigned cast(RTCScene scene, const RecordedRay& ray);
// Every ray, in contiguous chunks over `threads` threads; returns the hits.
std::uint64_t replay(RTCScene scene, std::span<const RecordedRay> rays, int threads);

// A second Cornell box whose Embree scene has other flags and build quality
// (rebuilt: every geometry is marked modified before the commit).
std::unique_ptr<Scene> cornell_box_with(RTCSceneFlags flags, RTCBuildQuality quality);

double process_cpu_seconds();
double wall_seconds();

}  // namespace candela::bench
