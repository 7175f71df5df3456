#pragma once
// Running the probes of a scene given as a JSON string (the analytic probe tests).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "integrators/integrator_plan.h"
#include "integrators/probe_runner.h"
#include "scenes/scene_loader.h"

namespace candela::test {

// Every probe of the scene to a fixed number of samples, paths as deep as the scene's render.max_depth.
inline ProbeRun run_scene_probes(const std::string& json, std::uint64_t samples, std::uint64_t seed,
                                 const std::string& file) {
  const SceneDescription d = parse_scene(json, file);
  const auto scene = Scene::build(d);
  ProbeRunSettings s;
  s.samples = samples;
  s.seed = seed;
  s.tracer.max_depth = d.render.max_depth;
  return run_probes(*scene, d.probes, s);
}

// A probe run through the integrator layer, with what it points into kept alive.
struct IntegratorProbeRun {
  std::unique_ptr<SceneDescription> description;  // the run's probes point into its probes
  std::unique_ptr<Scene> scene;
  IntegratorPlan plan;
  ProbeRun run;
  double seconds = 0.0;  // wall time of measure() (the photon integrator's includes building its maps)
};

// Every probe of the scene through make_integrator + Integrator::measure, as `candela measure --integrator kind`
// does: samples are the path tracer's samples per point, or the photon integrator's passes. The path tracer gets
// exactly the settings run_scene_probes gives run_probes (the probes' roulette threshold, the scene's max_depth),
// so its figures are the same; the photon integrator gets `photon` with the scene's max_depth.
inline IntegratorProbeRun measure_scene_probes(const std::string& json, IntegratorKind kind, std::uint64_t samples,
                                               std::uint64_t seed, const std::string& file,
                                               const PhotonMapSettings& photon = {},
                                               const std::optional<SppmSettings>& sppm = std::nullopt) {
  IntegratorProbeRun m;
  m.description = std::make_unique<SceneDescription>(parse_scene(json, file));
  m.scene = Scene::build(*m.description);
  IntegratorSettings settings;
  settings.kind = kind;
  settings.path = ProbeRunSettings{}.tracer;
  settings.path.max_depth = m.description->render.max_depth;
  settings.photon = photon;
  settings.photon.max_depth = m.description->render.max_depth;
  // SPPM in the analytic suite: 4000 photons per pass unless given (its passes are many and cheap there).
  if (sppm) settings.sppm = *sppm;
  else settings.sppm.photons = 4000;
  settings.sppm.max_depth = m.description->render.max_depth;
  m.plan = plan_integrator(*m.scene, settings);
  const auto integrator = make_integrator(*m.scene, settings, m.plan);
  ProbeRunSettings s;
  s.samples = samples;
  s.seed = seed;
  const auto t0 = std::chrono::steady_clock::now();
  m.run = integrator->measure(m.description->probes, s);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

// What the photon integrator's plan built ("" for the path tracer): which part of its estimate can be biased.
inline std::string photon_maps(const IntegratorProbeRun& m) {
  if (m.plan.kind != IntegratorKind::photon) return "";
  if (!m.plan.global_map && !m.plan.caustic_map) return "  maps: none";
  return std::string("  maps:") + (m.plan.global_map ? " global" : "") + (m.plan.caustic_map ? " caustic" : "");
}

// The photon integrator's plan built no photon map: its estimate is next-event estimation (and emission seen along a
// luminance probe's cone), with no density-estimation bias. (Trivially true for the path tracer.)
inline void expect_no_photon_maps(const IntegratorProbeRun& m) {
  EXPECT_FALSE(m.plan.global_map) << m.plan.global_reason;
  EXPECT_FALSE(m.plan.caustic_map) << m.plan.caustic_reason;
}

// The analytic probe cases (tests/integrators/probe_test.cpp, probe_analytic_more_test.cpp), each run through both
// integrators: the suite is instantiated once, in probe_test.cpp, as ProbeAnalytic/Integrators.Case/Path and /Photon.
class ProbeAnalytic : public testing::TestWithParam<IntegratorKind> {
 protected:
  IntegratorKind kind() const { return GetParam(); }
  bool photon() const { return GetParam() == IntegratorKind::photon; }
  bool sppm() const { return GetParam() == IntegratorKind::sppm; }
  bool pass_based() const { return GetParam() != IntegratorKind::path; }
  const char* integrator_name() const { return photon() ? "photon" : sppm() ? "sppm" : "path"; }
  // The path tracer's samples per point, or the pass-based integrators' passes.
  std::uint64_t samples(std::uint64_t path, std::uint64_t photon_passes) const { return pass_based() ? photon_passes : path; }
};

}  // namespace candela::test
