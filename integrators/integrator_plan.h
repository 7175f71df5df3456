#pragma once
// Which integrator a scene gets, and what it builds: `--integrator
// path|photon|auto` on render and measure, the scene key render.integrator.
//
// auto takes the path tracer unless light from a delta light (point, spot,
// goniometric, a directional light without angular diameter) reaches a
// non-specular surface through a chain of specular (mirror, glass) surfaces:
// the path tracer cannot sample such paths at all, the photon integrator's
// caustic map can. The photon integrator leaves out what the scene does not
// need: no caustic map without specular surfaces, no global map when no light
// can be reflected diffusely twice (every non-specular surface is black, or
// the only one is a flat shape with nothing specular to send light back).

#include <memory>
#include <string>

#include "integrators/integrator.h"
#include "integrators/path_tracer.h"
#include "integrators/photon_map_settings.h"
#include "integrators/sppm_settings.h"
#include "scenes/scene.h"

namespace candela {

enum class IntegratorKind { automatic, path, photon, sppm };

// "auto", "path", "photon", "sppm"; anything else throws std::invalid_argument with
// `where` (an option or key path) and the names accepted.
IntegratorKind parse_integrator_kind(const std::string& text, const std::string& where);
std::string to_string(IntegratorKind kind);

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::automatic;
  PathTracerSettings path;
  PhotonMapSettings photon;
  SppmSettings sppm;
};

struct IntegratorPlan {
  IntegratorKind kind = IntegratorKind::path;  // resolved: path or photon
  std::string reason;                          // why (for auto: what the scene has)
  bool caustic_map = false, global_map = false;
  std::string caustic_reason, global_reason;
};

// Deterministic and cheap (at most a few thousand particles traced).
IntegratorPlan plan_integrator(const Scene& scene, const IntegratorSettings& settings);
std::unique_ptr<Integrator> make_integrator(const Scene& scene, const IntegratorSettings& settings,
                                            const IntegratorPlan& plan);

}  // namespace candela
