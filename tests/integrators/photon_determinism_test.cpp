// The photon integrator is deterministic: the same seed gives bit-identical photon maps and probe results with
// one thread and with two (tbb's scheduling must not leak into the results).

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <tbb/global_control.h>

#include "integrators/integrator_plan.h"
#include "integrators/photon_integrator.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// The glass slab over a grey floor (both maps) with a dispersive BK7 slab: caustic and global photons, hero-only ones.
const char* kScene = R"({
  "render": {"max_depth": 16},
  "materials": {"glass": {"type": "dielectric", "ior": "BK7"}, "grey": {"type": "lambert", "reflectance": 0.5}},
  "shapes": [{"type": "rectangle", "corner": [-2, 0.8, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "glass"},
             {"type": "rectangle", "corner": [-2, 0.5, -2], "edge1": [4, 0, 0], "edge2": [0, 0, 4], "material": "glass"},
             {"type": "rectangle", "corner": [-1, 0, 1], "edge1": [2, 0, 0], "edge2": [0, 0, -2], "material": "grey"}],
  "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cone_angle": 30, "spectrum": "A",
              "intensity": 1000}],
  "probes": [{"name": "floor", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
             {"name": "off", "type": "illuminance", "position": [0.5, 0, 0.2], "normal": [0, 1, 0]}]
})";

bool same_photons(const PhotonMap& a, const PhotonMap& b) {
  const auto& pa = a.tree.photons();
  const auto& pb = b.tree.photons();
  return pa.size() == pb.size() && std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Photon)) == 0;
}

TEST(PhotonDeterminism, SameSeedSameMapsAndProbesForOneAndTwoThreads) {
  const SceneDescription d = parse_scene(kScene, "determinism.json");
  const auto scene = Scene::build(d);
  IntegratorSettings settings;
  settings.kind = IntegratorKind::photon;
  settings.photon.caustic_photons = 20'000;
  settings.photon.global_photons = 10'000;
  settings.photon.probe_samples = 8;
  settings.photon.max_depth = d.render.max_depth;
  const IntegratorPlan plan = plan_integrator(*scene, settings);
  ASSERT_TRUE(plan.caustic_map);
  ASSERT_TRUE(plan.global_map);
  PhotonIntegrator photon(*scene, settings.photon, true, true);
  PhotonIntegrator::PassMaps maps[2];
  for (int t = 0; t < 2; ++t) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(t + 1));
    maps[t] = photon.build_pass(9, 3);
  }
  ASSERT_TRUE(maps[0].caustic && maps[1].caustic && maps[0].global && maps[1].global);
  EXPECT_GT(maps[0].caustic->tree.size(), 1000u);
  EXPECT_GT(maps[0].global->tree.size(), 1000u);
  EXPECT_TRUE(same_photons(*maps[0].caustic, *maps[1].caustic));
  EXPECT_TRUE(same_photons(*maps[0].global, *maps[1].global));
  // A different seed gives different photons (the comparison can fail).
  const auto other = photon.build_pass(10, 3);
  EXPECT_FALSE(same_photons(*maps[0].caustic, *other.caustic));

  const auto integrator = make_integrator(*scene, settings, plan);
  ProbeRun runs[2];
  for (int t = 0; t < 2; ++t) {
    ProbeRunSettings s;
    s.samples = 4;
    s.seed = 9;
    s.threads = t + 1;
    runs[t] = integrator->measure(d.probes, s);
  }
  for (std::size_t p = 0; p < d.probes.size(); ++p) {
    const auto& a = runs[0].probes[p].points[0];
    const auto& b = runs[1].probes[p].points[0];
    EXPECT_GT(a.photopic.mean(), 0.0);
    EXPECT_EQ(a.photopic.mean(), b.photopic.mean()) << p;
    EXPECT_EQ(a.photopic.standard_error(), b.photopic.standard_error()) << p;
    EXPECT_EQ(a.scotopic.mean(), b.scotopic.mean()) << p;
    std::printf("probe %zu: %.9g lx (1 thread) %.9g lx (2 threads)\n", p, a.photopic.mean(), b.photopic.mean());
  }
}

}  // namespace
}  // namespace candela
