#pragma once
// The parameters of the photon integrator (integrators/photon_integrator.h),
// each reported with the value used. Counts are per pass: every pass emits
// its own photons at its own wavelengths and is an independent estimate.

#include <cstdint>
#include <string>

namespace candela {

// The density-estimation kernel of the radiance estimate. Both are normalised
// over the disk of the k-th nearest photon's distance r, and both sum over the
// k - 1 photons inside it: the k-th one only sets r. Under k-nearest-neighbour
// estimation this is what makes the estimate unbiased for a locally uniform
// photon density (for a Poisson process pi r_k^2 rho is Gamma(k) distributed
// and E[(k-1) / (pi r_k^2)] = rho; García et al. 2014); the bias left comes
// from the density's curvature over the disk, grad^2 E <rho^2> / 4 to second
// order, with <rho^2> / r^2 = 1/3 (Epanechnikov), 0.346 (cone, k_cone 1.1) and
// 0.45 (cone, k_cone 2). Measured under a point light at r = 0.3 h
// (tests/integrators/photon_kernel_bias_test.cpp): -4.20 +- 0.13 %, -4.37 +-
// 0.13 % and -5.61 +- 0.09 %. Epanechnikov is the default: the smallest
// second moment, so the least bias at a given radius, and weights that fall
// smoothly to 0 at r. On a uniform density with k = 50 all three are
// unbiased within 0.2 % (measured: -0.28 +- 0.19 %, -0.25 +- 0.18 %,
// -0.20 +- 0.15 %).
enum class PhotonKernel {
  epanechnikov,  // K = (2 / (pi r^2)) (1 - d^2 / r^2)
  cone,          // Jensen's cone filter, w = 1 - d / (k_cone r), normalised by (1 - 2 / (3 k_cone)) pi r^2
};

struct PhotonMapSettings {
  std::uint64_t global_photons = 50'000;    // emitted per pass for the global map
  std::uint64_t caustic_photons = 200'000;  // emitted per pass for the caustic map
  int global_k = 50, caustic_k = 50;        // nearest photons per radiance estimate (images)
  // A probe takes one caustic estimate per pass at its point, whose noise is about 1 / sqrt(k - 1): probes use
  // more photons (the bias stays small where the irradiance is smooth over the disk; measured in the tests).
  int probe_caustic_k = 400;
  // Largest radius of a radiance estimate, metres; 0: from the scene, 5 % of
  // its bounding-sphere radius (global; and the caustic estimate of probes,
  // where the irradiance is smooth at that scale) and 1 % (caustic, images).
  float global_max_radius = 0.0f, caustic_max_radius = 0.0f;
  PhotonKernel kernel = PhotonKernel::epanechnikov;
  float cone_k = 1.1f;   // the cone filter's parameter (>= 1)
  int gather_rays = 4;   // final-gather rays per camera sample (or probe sample) at the first diffuse point
  // The lecture's shadow photons (integrators/shadow_photon_hint.h): a visibility hint that lets next-event
  // estimation skip shadow rays where nearby photons agree. An approximation, off by default.
  bool shadow_photons = false;
  std::uint64_t shadow_photon_count = 50'000;  // emitted per pass
  int shadow_k = 16;
  int probe_samples = 64;  // probe samples per point and pass (each with its own next-event and gather rays)
  int max_depth = 16;    // scattering events of photons and camera paths
};

std::string to_string(PhotonKernel kernel);

}  // namespace candela
