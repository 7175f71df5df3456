#pragma once
// The integrator layer: the one interface that `candela render` (images) and
// `candela measure` (probes) call, whatever estimator is behind it.
//
//  * path:   the path tracer (integrators/path_tracer.h): unbiased; every
//            pixel or probe sample is independent, so standard errors are
//            exact error bars.
//  * photon: Jensen's two-pass photon mapping (integrators/photon_integrator.h):
//            each pass emits photons at its own set of wavelengths, builds its
//            maps and then estimates every pixel or probe once; passes are
//            independent, so the spread of the per-pass estimates is an exact
//            error bar for the noise, while the density estimation's bias
//            (which does not fall with more passes) is stated separately.
//
// An integrator is built once for a prepared scene and is read-only while it
// renders or measures (every method is const and may run on many threads).

#include <memory>
#include <string>
#include <vector>

#include "integrators/camera.h"
#include "integrators/film.h"
#include "integrators/probe_runner.h"
#include "integrators/renderer.h"
#include "scenes/probe_description.h"
#include "scenes/scene.h"

namespace candela {

// A setting as it is reported (EXR attributes, the JSON run record, `candela info`).
struct IntegratorParameter {
  std::string name;
  std::string value;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // "path" or "photon": the name --integrator takes.
  virtual std::string name() const = 0;
  // One sentence: what the estimator does.
  virtual std::string summary() const = 0;
  // Every parameter the estimator uses, with the value used.
  virtual std::vector<IntegratorParameter> parameters() const = 0;
  // What a standard error it reports covers (the meaning of stderr.Y and of
  // std_error in the probe results).
  virtual std::string error_meaning() const = 0;

  // Accumulates the image into film (which must match the camera's size).
  // settings.tracer is the path tracer's; other integrators use their own.
  virtual RenderStats render(const Camera& camera, const RenderSettingsResolved& settings, Film& film,
                             const RenderControl& control) const = 0;
  // Estimates every probe to the stopping rule of settings (samples are
  // passes for a pass-based integrator).
  virtual ProbeRun measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const = 0;
};

}  // namespace candela
