#pragma once
// Running the probes of a scene given as a JSON string (the analytic probe tests).

#include <cstdint>
#include <string>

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

}  // namespace candela::test
