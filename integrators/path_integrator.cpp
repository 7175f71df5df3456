#include "integrators/path_integrator.h"

#include <sstream>

#include "integrators/wavelength_parameters.h"

namespace candela {

PathIntegrator::PathIntegrator(const Scene& scene, PathTracerSettings settings) : scene_(scene), settings_(settings) {}

std::string PathIntegrator::summary() const {
  return "path tracer: next-event estimation and BSDF sampling combined by MIS, Russian roulette";
}

std::vector<IntegratorParameter> PathIntegrator::parameters() const {
  std::ostringstream threshold;
  threshold << settings_.roulette_threshold;
  std::vector<IntegratorParameter> p = {{"max_depth", std::to_string(settings_.max_depth)},
                                        {"roulette_depth", std::to_string(settings_.roulette_depth)},
                                        {"roulette_threshold", threshold.str()}};
  add_wavelength_parameters(scene_.wavelengths(), p);
  return p;
}

std::string PathIntegrator::error_meaning() const {
  return "standard error of the mean of independent, unbiased samples";
}

RenderStats PathIntegrator::render(const Camera& camera, const RenderSettingsResolved& settings, Film& film,
                                   const RenderControl& control) const {
  RenderSettingsResolved s = settings;
  s.tracer = settings_;
  return render_image(scene_, camera, s, film, control);
}

ProbeRun PathIntegrator::measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const {
  ProbeRunSettings s = settings;
  s.tracer = settings_;
  return run_probes(scene_, probes, s);
}

}  // namespace candela
