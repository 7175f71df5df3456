#pragma once
// The radiance and irradiance estimates of a photon map (the lecture's
// L_r(x, Theta) ~ sum_p f(x, Theta, Psi_p) dPhi_p / (pi r^2), with a kernel):
// the k nearest photons within the map's largest radius, of which the k-th
// only sets the radius r and the k - 1 inside it are summed with the kernel's
// weights (see PhotonKernel: unbiased for a locally uniform density). When
// fewer than k photons lie within the largest radius R, r = R and every photon
// found is summed (a fixed-radius estimate, unbiased for a uniform density too).
//
// Normal test: a photon counts only if it arrived at the same side of a
// surface oriented like the query's (its normal within ~25 degrees of the
// query's front normal), so photons on the back of a thin wall or on the
// other wall of a corner are left out.

#include <vector>

#include "integrators/next_event.h"
#include "integrators/photon_kd_tree.h"
#include "integrators/photon_map_settings.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

struct PhotonMap {
  PhotonKdTree tree;
  int k = 50;
  float max_radius = 0.0f;
  PhotonKernel kernel = PhotonKernel::epanechnikov;
  float cone_k = 1.1f;
};

// A photon's power at a query's wavelengths: a hero-only photon (after a dispersive event) stands for all four
// samples with its hero power; when the query's own path kept only its hero too, that factor is counted once,
// by the path.
SampledSpectrum photon_power_at(const Photon& photon, const SampledWavelengths& lambda);

// Reflected radiance toward point.wo (W m^-2 sr^-1 nm^-1 at lambda), with the
// front normal n (geometric, on wo's side). scratch is reused between calls.
SampledSpectrum photon_radiance(const PhotonMap& map, const ShadingPoint& point, const glm::vec3& n,
                                const SampledWavelengths& lambda, std::vector<PhotonNeighbour>& scratch);
// Irradiance at p on a surface of front normal n (W m^-2 nm^-1 at lambda), from k photons within max_radius
// (0: the map's own).
SampledSpectrum photon_irradiance(const PhotonMap& map, const glm::vec3& p, const glm::vec3& n,
                                  const SampledWavelengths& lambda, std::vector<PhotonNeighbour>& scratch, int k = 0,
                                  float max_radius = 0.0f);

}  // namespace candela
