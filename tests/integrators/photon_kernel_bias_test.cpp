// The density estimate's bias, kernel by kernel, measured against its
// derivation. Photons from a delta light onto a black floor (reflectance 0):
// the global map then holds exactly the direct hits, and photon_irradiance at
// a floor point estimates the direct irradiance E there.
//
// Fixed radius r (fewer than k photons inside it): every photon of the disk
// is summed with the kernel's weight K, and for photons drawn independently
// the estimate's expectation is exactly the kernel-smoothed irradiance
// integral K(rho) E(x + rho) dA. To second order, with K radially symmetric
// (<rho_i rho_j> = delta_ij <rho^2> / 2),
//   bias = (1/2) sum_ij H_ij <rho_i rho_j> = laplacian(E) <rho^2>_K / 4,
// <rho^2>_K = integral rho^2 K dA over the disk:
//   Epanechnikov  K = 2 (1 - rho^2/r^2) / (pi r^2):                 <rho^2> = r^2 / 3
//   cone          K = (1 - rho / (k r)) / ((1 - 2 / (3k)) pi r^2):   <rho^2> = r^2 (1/2 - 2/(5k)) / (1 - 2/(3k))
//                 (k = 1.1: 0.34615 r^2; k = 2: 0.45 r^2; k -> infinity: the box, r^2 / 2).
// Under a point source at height h, E = I h / (h^2 + rho^2)^(3/2) and on the axis laplacian(E) = -6 I / h^4, so the
// relative bias there is -(3/2) <rho^2> / h^2.
//
// k nearest neighbours: the k-th photon sets r and is excluded, and the k - 1 inside are, given r, uniform over the
// disk for a locally uniform density, so E[estimate | r] = (k - 1) Phi_photon / (pi r^2) for every normalised
// kernel, and pi r^2 N / A ~ Beta(k, N - k + 1) gives E[(k - 1) / (pi r^2)] = N / A: unbiased for any kernel (the
// bias García et al. 2014 found for the cone filter comes from counting the k-th photon). The curvature bias is
// then the one above with r^2 replaced by E[r^2] ~ k / (pi density).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "integrators/photon_density.h"
#include "integrators/photon_tracer.h"
#include "integrators/running_statistics.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

struct KernelCase {
  const char* name;
  PhotonKernel kernel;
  float cone_k;
};
const KernelCase kKernels[] = {
    {"epanechnikov", PhotonKernel::epanechnikov, 1.1f},
    {"cone k=1.1", PhotonKernel::cone, 1.1f},
    {"cone k=2", PhotonKernel::cone, 2.0f},
};

// <rho^2>_K / r^2.
double second_moment(const KernelCase& c) {
  if (c.kernel == PhotonKernel::epanechnikov) return 1.0 / 3.0;
  const double k = c.cone_k;
  return (0.5 - 2.0 / (5.0 * k)) / (1.0 - 2.0 / (3.0 * k));
}
// The kernel per unit area at distance rho within radius r (as photon_density.cpp defines it).
double kernel_at(const KernelCase& c, double rho, double r) {
  if (c.kernel == PhotonKernel::epanechnikov) return 2.0 / (kPi * r * r) * (1.0 - rho * rho / (r * r));
  const double k = c.cone_k;
  return (1.0 - rho / (k * r)) / ((1.0 - 2.0 / (3.0 * k)) * kPi * r * r);
}

// A spot light (hard edge, 20 degrees) at height h = 1 over a black floor: photons land only near the axis.
constexpr double kH = 1.0, kConeDeg = 20.0;
const char* kSpotScene = R"({
  "render": {"max_depth": 4},
  "materials": {"black": {"type": "lambert", "reflectance": 0}},
  "shapes": [{"type": "rectangle", "corner": [-0.4, 0, 0.4], "edge1": [0.8, 0, 0], "edge2": [0, 0, -0.8], "material": "black"}],
  "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "cone_angle": 20,
              "spectrum": {"nm": [360, 830], "values": [1, 1]}, "radiant_intensity": 1}]
})";

// The photon map of one independent set (pass) of photons, and the spectral intensity I every photon's power
// implies (all carry I Omega / N, Omega the beam's solid angle).
struct PhotonSet {
  PhotonMap map;
  double intensity = 0.0;
};
PhotonSet photon_set(const Scene& scene, std::uint64_t photons, std::uint64_t pass) {
  const SampledWavelengths lambda = SampledWavelengths::sample_uniform(0.5);
  PhotonTraceStats stats;
  std::vector<Photon> p = trace_photons(scene, PhotonMapKind::global, photons, 4, lambda, 17, pass, stats);
  EXPECT_FALSE(p.empty());
  PhotonSet s;
  const double omega = 2.0 * kPi * (1.0 - std::cos(kConeDeg * kPi / 180.0));
  s.intensity = p.empty() ? 0.0 : p[0].power[0] * static_cast<double>(photons) / omega;
  s.map.tree = PhotonKdTree(std::move(p));
  return s;
}

// E at (x, 0, z) on the floor (facing up) with the kernel c, at the set's wavelengths' first sample.
double irradiance_at(PhotonSet& s, const KernelCase& c, double x, double z, int k, float max_radius,
                     std::vector<PhotonNeighbour>& scratch) {
  s.map.kernel = c.kernel;
  s.map.cone_k = c.cone_k;
  const SampledWavelengths lambda = SampledWavelengths::sample_uniform(0.5);
  return photon_irradiance(s.map, {static_cast<float>(x), 0.0f, static_cast<float>(z)}, {0.0f, 1.0f, 0.0f}, lambda,
                           scratch, k, max_radius)[0];
}

// (a) Fixed radius r = 0.3 h on the axis: the measured mean over 64 independent sets of 10^4 photons against
// E + the second-order bias, within 4 standard errors plus the Taylor remainder (from the exact smoothed value by
// quadrature). The bias is resolved (more than 4 sigma from 0), and so is the difference between the Epanechnikov
// and the k = 2 cone kernels (same photons, so their difference has a smaller error).
TEST(PhotonKernelBias, FixedRadiusBiasIsTheKernelsSecondMomentTimesTheCurvature) {
  const SceneDescription d = parse_scene(kSpotScene, "bias.json");
  const auto scene = Scene::build(d);
  constexpr double r = 0.3 * kH;
  constexpr int kSets = 64;
  constexpr int kHuge = 1 << 30;  // more than any disk holds: r is the max radius
  std::vector<PhotonNeighbour> scratch;
  RunningStatistics rel[3], diff;
  double intensity = 0.0;
  for (int m = 0; m < kSets; ++m) {
    PhotonSet s = photon_set(*scene, 10'000, static_cast<std::uint64_t>(m));
    intensity = s.intensity;
    const double exact = s.intensity / (kH * kH);
    double v[3];
    for (int i = 0; i < 3; ++i) {
      v[i] = irradiance_at(s, kKernels[i], 0.0, 0.0, kHuge, static_cast<float>(r), scratch) / exact - 1.0;
      rel[i].add(v[i]);
    }
    diff.add(v[0] - v[2]);
  }
  std::printf("fixed radius r = %.2f h, %d sets of 10^4 photons, on the axis (I = %.6g W/sr/nm):\n", r / kH, kSets,
              intensity);
  std::printf("  %-13s %12s %12s %12s %12s %10s\n", "kernel", "measured", "sigma", "2nd order", "exact", "<rho^2>/r^2");
  double predicted[3], smoothed[3];
  for (int i = 0; i < 3; ++i) {
    predicted[i] = -1.5 * second_moment(kKernels[i]) * r * r / (kH * kH);
    // The exact expectation: integral K(rho) E(rho) 2 pi rho d rho over the disk (Simpson), relative to E(0).
    constexpr int kSteps = 4000;
    double sum = 0.0;
    for (int j = 0; j <= kSteps; ++j) {
      const double rho = r * j / kSteps;
      const double f = kernel_at(kKernels[i], rho, r) * kH * kH * kH / std::pow(kH * kH + rho * rho, 1.5) * 2.0 * kPi * rho;
      sum += f * (j == 0 || j == kSteps ? 1.0 : (j % 2 ? 4.0 : 2.0));
    }
    smoothed[i] = sum * (r / kSteps) / 3.0 - 1.0;
    std::printf("  %-13s %12.5f %12.5f %12.5f %12.5f %10.5f\n", kKernels[i].name, rel[i].mean(),
                rel[i].standard_error(), predicted[i], smoothed[i], second_moment(kKernels[i]));
    const double remainder = std::abs(smoothed[i] - predicted[i]);
    EXPECT_LT(std::abs(rel[i].mean() - predicted[i]), 4.0 * rel[i].standard_error() + remainder) << kKernels[i].name;
    EXPECT_GT(std::abs(rel[i].mean()), 4.0 * rel[i].standard_error()) << kKernels[i].name << ": bias not resolved";
  }
  const double d_pred = predicted[0] - predicted[2], d_rem = std::abs((smoothed[0] - smoothed[2]) - d_pred);
  std::printf("  epanechnikov - cone k=2: measured %.5f +- %.5f, 2nd order %.5f, exact %.5f\n", diff.mean(),
              diff.standard_error(), d_pred, smoothed[0] - smoothed[2]);
  EXPECT_LT(std::abs(diff.mean() - d_pred), 4.0 * diff.standard_error() + d_rem);
  EXPECT_GT(std::abs(diff.mean()), 4.0 * diff.standard_error()) << "the kernels' difference is not resolved";
  std::printf("SUMMARY relative bias at r = 0.3 h (point light, on the axis): epanechnikov %.4f +- %.4f (pred %.4f) | "
              "cone 1.1 %.4f +- %.4f (pred %.4f) | cone 2 %.4f +- %.4f (pred %.4f)\n",
              rel[0].mean(), rel[0].standard_error(), predicted[0], rel[1].mean(), rel[1].standard_error(),
              predicted[1], rel[2].mean(), rel[2].standard_error(), predicted[2]);
}

// (b) The default settings (50 000 global photons, k = 50, max radius 5 % of the scene's radius): the k-nearest
// radius is ~1 cm here, so the derived curvature bias is about -(1/2) E[r^2] / h^2 = -(1/2) k Omega / (pi N) =
// -6e-5 relative on the axis (and |laplacian E| / E is largest there on this floor). Stated bound: 1e-3; the
// measurement resolves 4 sigma = 0.9 % (enough to see the 2 % of counting the k-th photon). Measured
// as the mean relative error over a grid of points 6 cm apart (disjoint disks) and 64 independent sets.
TEST(PhotonKernelBias, DefaultSettingsBiasIsWithinTheDerivedBound) {
  const SceneDescription d = parse_scene(kSpotScene, "bias.json");
  const auto scene = Scene::build(d);
  const PhotonMapSettings defaults;
  const float max_radius = 0.05f * scene->bounding_radius();
  constexpr double kBound = 1e-3;
  constexpr int kSets = 64;
  std::vector<PhotonNeighbour> scratch;
  RunningStatistics rel[3];  // the same photon sets for every kernel
  for (int m = 0; m < kSets; ++m) {
    PhotonSet s = photon_set(*scene, defaults.global_photons, 1000 + static_cast<std::uint64_t>(m));
    for (int c = 0; c < 3; ++c) {
      double sum = 0.0;
      int n = 0;
      for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j, ++n) {
          const double x = 0.06 * i, z = 0.06 * j, rho2 = x * x + z * z;
          const double exact = s.intensity * kH / std::pow(kH * kH + rho2, 1.5);
          sum += irradiance_at(s, kKernels[c], x, z, defaults.global_k, max_radius, scratch) / exact - 1.0;
        }
      rel[c].add(sum / n);
    }
  }
  for (int c = 0; c < 3; ++c) {
    std::printf("default settings (k %d, max radius %.4f m), %-13s relative bias %+.5f +- %.5f (bound %g)\n",
                defaults.global_k, max_radius, kKernels[c].name, rel[c].mean(), rel[c].standard_error(), kBound);
    EXPECT_LT(std::abs(rel[c].mean()), 4.0 * rel[c].standard_error() + kBound) << kKernels[c].name;
    // Resolution (4 sigma, about 0.9 %): counting the k-th photon would add 1 / (k - 1) = 2 %; the test sees that.
    EXPECT_LT(4.0 * rel[c].standard_error() + kBound, 1.0 / (defaults.global_k - 1)) << kKernels[c].name;
  }
}

// The k-nearest estimate (k = 50, r from the 50th photon, which is excluded) on a uniform density: a directional
// light on a 2 m x 2 m black floor, 50 000 photons per set, 17 x 17 points 0.1 m apart at least 0.2 m (> 5 r)
// from the edges. Unbiased for both kernels (see the top): the mean relative error is 0 within 4 sigma, and sigma
// is small enough to see the 1 / (k - 1) = 2 % of counting the k-th photon.
TEST(PhotonKernelBias, NearestNeighbourEstimateIsUnbiasedOnAUniformDensity) {
  const SceneDescription d = parse_scene(R"({
    "render": {"max_depth": 4},
    "materials": {"black": {"type": "lambert", "reflectance": 0}},
    "shapes": [{"type": "rectangle", "corner": [-1, 0, 1], "edge1": [2, 0, 0], "edge2": [0, 0, -2], "material": "black"}],
    "lights": [{"type": "directional", "direction": [0, -1, 0], "spectrum": {"nm": [360, 830], "values": [1, 1]},
                "irradiance": 470}]
  })", "uniform.json");
  const auto scene = Scene::build(d);
  constexpr int kSets = 16, k = 50;
  const double exact = 1.0;  // W m^-2 nm^-1: 470 W/m^2 over the 470 nm of the flat spectrum
  std::vector<PhotonNeighbour> scratch;
  RunningStatistics rel[3];  // the same photon sets for every kernel
  for (int m = 0; m < kSets; ++m) {
    const SampledWavelengths lambda = SampledWavelengths::sample_uniform(0.5);
    PhotonTraceStats stats;
    PhotonSet s;
    s.map.tree = PhotonKdTree(
        trace_photons(*scene, PhotonMapKind::global, 50'000, 4, lambda, 23, static_cast<std::uint64_t>(m), stats));
    for (int c = 0; c < 3; ++c) {
      double sum = 0.0;
      int n = 0;
      for (int i = -8; i <= 8; ++i)
        for (int j = -8; j <= 8; ++j, ++n)
          sum += irradiance_at(s, kKernels[c], 0.1 * i, 0.1 * j, k, 1.0f, scratch) / exact - 1.0;
      rel[c].add(sum / n);
    }
  }
  for (int c = 0; c < 3; ++c) {
    std::printf("uniform density, k-nearest (k %d), %-13s relative bias %+.5f +- %.5f\n", k, kKernels[c].name,
                rel[c].mean(), rel[c].standard_error());
    EXPECT_LT(std::abs(rel[c].mean()), 4.0 * rel[c].standard_error()) << kKernels[c].name;
    EXPECT_LT(4.0 * rel[c].standard_error(), 0.5 / (k - 1)) << kKernels[c].name;
  }
}

}  // namespace
}  // namespace candela
