// Non-finite samples are counted, never hidden: a BSDF that returns NaN makes
// the film's and the probes' counters non-zero, and every shipped scene
// renders and measures with none, through every integrator.

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "integrators/integrator_plan.h"
#include "integrators/probe_runner.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// A deliberately broken material: every value it returns is NaN.
class NanBsdf final : public Bsdf {
 public:
  SampledSpectrum eval(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override {
    return SampledSpectrum(std::numeric_limits<float>::quiet_NaN());
  }
  float pdf(const glm::vec3&, const glm::vec3&, const SampledWavelengths&) const override { return 1.0f; }
  std::optional<BsdfSample> sample(const glm::vec3&, float, const glm::vec2&, SampledWavelengths&) const override {
    BsdfSample s;
    s.wi = {0.0f, 0.0f, 1.0f};
    s.f = SampledSpectrum(std::numeric_limits<float>::quiet_NaN());
    s.pdf = 1.0f;
    return s;
  }
  std::string describe() const override { return "NaN"; }
};

constexpr const char* kFloor = R"({
  "camera": {"position": [0, 1, 3], "look_at": [0, 0, 0], "resolution": [8, 8]},
  "materials": {"floor": {"type": "lambert", "reflectance": 0.5}},
  "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"}],
  "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 100}],
  "probes": [{"name": "above", "type": "illuminance", "position": [0, 1, 0], "normal": [0, -1, 0]},
             {"name": "look", "type": "luminance", "position": [0, 1, 1], "direction": [0, -0.70710678, -0.70710678]}]
})";

struct Counts {
  std::uint64_t film = 0, probes = 0;
};

Counts run(const SceneDescription& d, IntegratorKind kind, int spp, std::uint64_t probe_samples) {
  const auto scene = Scene::build(d);
  IntegratorSettings settings;
  settings.kind = kind;
  settings.path.max_depth = settings.photon.max_depth = settings.sppm.max_depth = std::min(d.render.max_depth, 8);
  settings.photon.global_photons = settings.photon.caustic_photons = 2000;
  settings.sppm.photons = 2000;
  const auto integrator = make_integrator(*scene, settings, plan_integrator(*scene, settings));
  Counts c;
  if (d.camera) {
    const auto& cam = *d.camera;
    const int w = std::min(cam.width, 16), h = std::max(1, std::min(cam.height, 16) * cam.height / std::max(1, cam.width));
    const Camera camera(cam.position, cam.look_at, cam.up, cam.fov_deg, w, h);
    RenderSettingsResolved r;
    r.spp = spp;
    Film film(w, h);
    integrator->render(camera, r, film, {});
    c.film = film.non_finite_samples();
  }
  if (!d.probes.empty()) {
    ProbeRunSettings s;
    s.samples = probe_samples;
    const ProbeRun run = integrator->measure(d.probes, s);
    for (const auto& p : run.probes)
      for (const auto& pt : p.points) c.probes += pt.non_finite;
  }
  return c;
}

TEST(NonFinite, ABrokenBsdfIsCountedByTheFilmAndTheProbes) {
  SceneDescription good = parse_scene(kFloor, "floor.json");
  const Counts clean = run(good, IntegratorKind::path, 4, 256);
  EXPECT_EQ(clean.film, 0u);
  EXPECT_EQ(clean.probes, 0u);
  SceneDescription bad = parse_scene(kFloor, "floor.json");
  bad.materials["floor"] = std::make_shared<NanBsdf>();
  for (IntegratorKind kind : {IntegratorKind::path, IntegratorKind::photon, IntegratorKind::sppm}) {
    const Counts broken = run(bad, kind, 4, kind == IntegratorKind::path ? 256 : 4);
    std::printf("%-6s non-finite samples with a NaN BSDF: film %llu, probes %llu\n", to_string(kind).c_str(),
                static_cast<unsigned long long>(broken.film), static_cast<unsigned long long>(broken.probes));
    EXPECT_GT(broken.film, 0u) << to_string(kind);
    EXPECT_GT(broken.probes, 0u) << to_string(kind);
  }
}

TEST(NonFinite, EveryShippedSceneHasNone) {
  int scenes = 0;
  for (const char* dir : {"/scenes", "/scenes/analytic"})
    for (const auto& entry : std::filesystem::directory_iterator(std::string(CANDELA_SOURCE_DIR) + dir)) {
      if (entry.path().extension() != ".json") continue;
      const SceneDescription d = load_scene_file(entry.path().string());
      ++scenes;
      for (IntegratorKind kind : {IntegratorKind::path, IntegratorKind::photon, IntegratorKind::sppm}) {
        const Counts c = run(d, kind, 2, kind == IntegratorKind::path ? 64 : 2);
        EXPECT_EQ(c.film, 0u) << entry.path() << " " << to_string(kind);
        EXPECT_EQ(c.probes, 0u) << entry.path() << " " << to_string(kind);
      }
    }
  std::printf("%d shipped scenes, each through path, photon and sppm: no non-finite sample\n", scenes);
  EXPECT_GE(scenes, 7);
}

}  // namespace
}  // namespace candela
