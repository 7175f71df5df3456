#pragma once
// The path tracer behind the Integrator interface: images by render_image
// (integrators/renderer.h), probes by run_probes (integrators/probe_runner.h).

#include "integrators/integrator.h"

namespace candela {

class PathIntegrator final : public Integrator {
 public:
  PathIntegrator(const Scene& scene, PathTracerSettings settings);

  std::string name() const override { return "path"; }
  std::string summary() const override;
  std::vector<IntegratorParameter> parameters() const override;
  std::string error_meaning() const override;
  RenderStats render(const Camera& camera, const RenderSettingsResolved& settings, Film& film,
                     const RenderControl& control) const override;
  ProbeRun measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const override;

 private:
  const Scene& scene_;
  PathTracerSettings settings_;
};

}  // namespace candela
