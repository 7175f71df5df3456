#include "bench/bench_support.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "candela/default_scene.h"
#include "integrators/film.h"
#include "scenes/scene_loader.h"

namespace candela::bench {
namespace {

// A description built, with its camera at kSize pixels wide (the height from its aspect ratio).
CornellBox prepared(SceneDescription d) {
  if (!d.camera) throw std::runtime_error(d.file + ": the scene has no camera");
  auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const int height = std::max(1, static_cast<int>(static_cast<double>(kSize) * c.height / c.width + 0.5));
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, kSize, height);
  return {std::move(d), std::move(scene), camera};
}

CornellBox load_cornell_box() { return prepared(parse_scene(kDefaultSceneJson, kDefaultSceneName)); }

class Recorder final : public RayObserver {
 public:
  void cast(RayKind kind, const Ray& ray) override { local_.local().push_back({ray, kind}); }
  std::vector<RecordedRay> take() {
    std::vector<RecordedRay> all;
    for (auto& v : local_) all.insert(all.end(), v.begin(), v.end());
    return all;
  }

 private:
  tbb::enumerable_thread_specific<std::vector<RecordedRay>> local_;
};

}  // namespace

const CornellBox& cornell_box() {
  static const CornellBox box = load_cornell_box();
  return box;
}

RenderSettingsResolved bench_settings(int threads) {
  RenderSettingsResolved s;
  s.spp = kSpp;
  s.tracer.max_depth = kMaxDepth;
  s.seed = kSeed;
  s.threads = threads;
  return s;
}

CornellBox load_bench_scene(const std::string& file) { return prepared(load_scene_file(file)); }

CornellBox cornell_box_with_mesh_sphere(int segments) {
  if (segments < 4) throw std::invalid_argument("a mesh sphere needs at least 4 segments");
  SceneDescription d = parse_scene(kDefaultSceneJson, kDefaultSceneName);
  if (!d.materials.count("white")) throw std::runtime_error("the default scene has no \"white\" material");
  TriangleMesh mesh;
  const int rings = segments / 2;
  const glm::dvec3 center(0.278, 0.25, 0.28);
  const double radius = 0.12, pi = 3.14159265358979323846;
  for (int r = 0; r <= rings; ++r)
    for (int k = 0; k <= segments; ++k) {
      const double theta = pi * r / rings, phi = 2.0 * pi * k / segments;
      mesh.positions.push_back(glm::vec3(
          center + radius * glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi))));
    }
  const auto at = [&](int r, int k) { return static_cast<std::uint32_t>(r * (segments + 1) + k); };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      // The pole rows' degenerate triangles are left out.
      if (r > 0) mesh.indices.insert(mesh.indices.end(), {at(r, k), at(r + 1, k), at(r, k + 1)});
      if (r + 1 < rings) mesh.indices.insert(mesh.indices.end(), {at(r, k + 1), at(r + 1, k), at(r + 1, k + 1)});
    }
  ShapeDescription shape;
  shape.geometry = std::move(mesh);
  shape.material = "white";
  shape.key_path = "bench: mesh sphere";
  d.shapes.push_back(std::move(shape));
  return prepared(std::move(d));
}

Recording record_rays(const CornellBox& box, const RenderSettingsResolved& settings) {
  Film film(box.camera.width(), box.camera.height());
  Recorder recorder;
  RenderControl control;
  control.observer = &recorder;
  const RenderStats stats = render_image(*box.scene, box.camera, settings, film, control);
  return {recorder.take(), stats.rays};
}

Recording record_rays() {
  RenderSettingsResolved settings = bench_settings(0);
  return record_rays(cornell_box(), settings);
}

unsigned cast(RTCScene scene, const RecordedRay& r) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (r.kind == RayKind::shadow) {
    RTCRay q;
    q.org_x = r.ray.origin.x, q.org_y = r.ray.origin.y, q.org_z = r.ray.origin.z;
    q.tnear = r.ray.tmin;
    q.dir_x = r.ray.direction.x, q.dir_y = r.ray.direction.y, q.dir_z = r.ray.direction.z;
    q.time = 0.0f;
    q.tfar = r.ray.tmax;
    q.mask = 0xFFFFFFFFu;
    q.id = 0;
    q.flags = 0;
    rtcOccluded1(scene, &context, &q);
    return q.tfar == -std::numeric_limits<float>::infinity() ? 1u : 0u;
  }
  RTCRayHit rh;
  rh.ray.org_x = r.ray.origin.x, rh.ray.org_y = r.ray.origin.y, rh.ray.org_z = r.ray.origin.z;
  rh.ray.tnear = r.ray.tmin;
  rh.ray.dir_x = r.ray.direction.x, rh.ray.dir_y = r.ray.direction.y, rh.ray.dir_z = r.ray.direction.z;
  rh.ray.time = 0.0f;
  rh.ray.tfar = r.ray.tmax;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &rh);
  return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? 1u : 0u;
}

std::uint64_t replay(RTCScene scene, std::span<const RecordedRay> rays, int threads) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::enumerable_thread_specific<std::uint64_t> hits(0);
  using Range = tbb::blocked_range<std::size_t>;
  tbb::parallel_for(Range(0, rays.size(), 4096), [&](const Range& r) {
    std::uint64_t h = 0;
    for (std::size_t i = r.begin(); i < r.end(); ++i) h += cast(scene, rays[i]);
    hits.local() += h;
  });
  return hits.combine([](std::uint64_t a, std::uint64_t b) { return a + b; });
}

std::unique_ptr<Scene> cornell_box_with(RTCSceneFlags flags, RTCBuildQuality quality) {
  auto scene = Scene::build(cornell_box().description);
  RTCScene s = scene->geometry().embree_scene();
  rtcSetSceneFlags(s, flags);
  rtcSetSceneBuildQuality(s, quality);
  for (unsigned id = 0; id < scene->geometry().shape_count(); ++id) {
    RTCGeometry g = rtcGetGeometry(s, id);
    rtcSetGeometryBuildQuality(g, quality);
    rtcCommitGeometry(g);
  }
  rtcCommitScene(s);
  return scene;
}

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace candela::bench
