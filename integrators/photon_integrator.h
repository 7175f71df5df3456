#pragma once
// Jensen's two-pass photon mapping, spectral, as the course presents it.
//
// Each pass draws one set of hero wavelengths (stratified over the passes),
// shared by all its photons and camera (or probe) paths, traces the photon
// maps the plan asks for (integrators/photon_tracer.h), builds their kd-trees
// and then estimates every pixel, or every probe point, once. Passes are
// independent, so the standard error over passes is an exact error bar for
// the noise; the density estimate's bias does not fall with more passes (it
// falls with more photons per pass) and is not part of that error bar.
//
// A camera path follows specular (delta) events; at its first non-specular
// point x the reflected radiance is split as in the lecture:
//   direct      next-event estimation (weight 1: emitters found otherwise add nothing),
//   caustics    the caustic map's radiance estimate at x (L S+ D paths),
//   indirect    final gathering: gather_rays BSDF-sampled rays from x, through
//               specular chains, to the first non-specular point y, where the
//               global map's radiance estimate stands for all light leaving y.
// Probes: an illuminance probe on a surface takes direct light by next-event
// estimation to every light, caustics from the caustic map's irradiance
// estimate, indirect light by cosine-weighted gathering into the global map;
// a probe in free space gathers too, but caustic light reaching it (which no
// surface near it records) is not estimated, and its warnings say so.
// Luminance probes trace their cone of rays like camera paths.

#include <atomic>
#include <optional>

#include "integrators/integrator.h"
#include "integrators/photon_density.h"
#include "integrators/photon_map_settings.h"
#include "integrators/photon_tracer.h"

namespace candela {

class PhotonIntegrator final : public Integrator {
 public:
  PhotonIntegrator(const Scene& scene, PhotonMapSettings settings, bool caustic_map, bool global_map);

  std::string name() const override { return "photon"; }
  std::string summary() const override;
  std::vector<IntegratorParameter> parameters() const override;
  std::string error_meaning() const override;
  RenderStats render(const Camera& camera, const RenderSettingsResolved& settings, Film& film,
                     const RenderControl& control) const override;
  ProbeRun measure(const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) const override;

  // One pass's maps (exposed for tests and benchmarks).
  struct PassMaps {
    SampledWavelengths lambda;
    std::optional<PhotonMap> caustic, global, shadow;
    PhotonTraceStats caustic_stats, global_stats, shadow_stats;
  };
  PassMaps build_pass(std::uint64_t seed, std::uint64_t pass) const;
  // Radiance arriving along -ray.direction at ray.origin at the pass's wavelengths (lambda may lose its
  // secondary wavelengths at a dispersive event).
  SampledSpectrum radiance(const PassMaps& maps, Ray ray, SampledWavelengths& lambda, SampleStream& stream,
                           RayCounts& counts) const;

  float global_max_radius() const { return global_radius_; }
  float caustic_max_radius() const { return caustic_radius_; }

 private:
  // The global map's radiance leaving the first non-specular point along ray (through specular chains).
  SampledSpectrum gathered(const PassMaps& maps, Ray ray, SampledWavelengths& lambda, SampleStream& stream, int depth,
                           RayCounts& counts, std::vector<PhotonNeighbour>& scratch) const;

  const Scene& scene_;
  PhotonMapSettings settings_;
  bool caustic_map_, global_map_;
  float global_radius_, caustic_radius_, probe_caustic_radius_;
};

}  // namespace candela
