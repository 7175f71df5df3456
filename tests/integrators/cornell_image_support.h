#pragma once
// What the image tests of the photon integrators share: the shipped Cornell
// box at a test resolution, its regions (a 4x4 grid of blocks, the surfaces by
// the shape each pixel's centre ray hits, the whole image) with their means
// and the path tracer's region standard errors (independent pixels), and the
// check that a film's spectral layer integrates to its own Y.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "imaging/spectral_binning.h"
#include "integrators/camera.h"
#include "integrators/film.h"
#include "integrators/renderer.h"
#include "integrators/running_statistics.h"
#include "photometry/photometric_constants.h"
#include "scenes/scene_loader.h"
#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"

namespace candela::test {

struct Cornell {
  SceneDescription description;
  std::unique_ptr<Scene> scene;
  Camera camera;
};

inline Cornell load_cornell(int size) {
  SceneDescription d = load_scene_file(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json");
  auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, size, size);
  return {std::move(d), std::move(scene), camera};
}

inline RenderSettingsResolved render_settings(int spp, std::uint64_t seed, int threads = 0) {
  RenderSettingsResolved s;
  s.spp = spp;
  s.seed = seed;
  s.threads = threads;
  return s;
}

inline double y_of(const Film& f, int x, int y) {
  double v[3];
  f.xyz(x, y, v);
  return v[1];
}

struct Region {
  std::string name;
  std::vector<int> pixels;  // y * width + x
};

// The 4x4 blocks, the seven surfaces (in the scene file's shape order) and the whole image.
inline std::vector<Region> cornell_regions(const Cornell& c, int size) {
  const int block = size / 4;
  std::vector<Region> r;
  for (int by = 0; by < 4; ++by)
    for (int bx = 0; bx < 4; ++bx) {
      Region g{"block " + std::to_string(bx) + "," + std::to_string(by), {}};
      for (int y = block * by; y < block * (by + 1); ++y)
        for (int x = block * bx; x < block * (bx + 1); ++x) g.pixels.push_back(y * size + x);
      r.push_back(std::move(g));
    }
  const char* names[] = {"floor", "ceiling", "back wall", "red wall", "green wall", "short block", "tall block"};
  std::vector<Region> surfaces;
  for (const char* n : names) surfaces.push_back({n, {}});
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const CameraRay cr = c.camera.generate_ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      Ray ray;
      ray.origin = cr.origin;
      ray.direction = cr.direction;
      const auto hit = c.scene->geometry().intersect(ray);
      if (hit && hit->shape_index < surfaces.size()) surfaces[hit->shape_index].pixels.push_back(y * size + x);
    }
  for (auto& sf : surfaces) r.push_back(std::move(sf));
  Region whole{"whole image", {}};
  for (int p = 0; p < size * size; ++p) whole.pixels.push_back(p);
  r.push_back(std::move(whole));
  return r;
}

inline double region_mean(const Film& f, const Region& r) {
  double sum = 0.0;
  for (int p : r.pixels) sum += y_of(f, p % f.width(), p / f.width());
  return sum / static_cast<double>(r.pixels.size());
}

// For independent pixels (the path tracer): the root of the summed pixel variances over N.
inline double region_standard_error(const Film& f, const Region& r) {
  double var = 0.0;
  for (int p : r.pixels) {
    const double e = f.y_standard_error(p % f.width(), p / f.width());
    var += e * e;
  }
  return std::sqrt(var) / static_cast<double>(r.pixels.size());
}

// Each region's mean from a pass-based integrator (the spread of its per-pass means, over_passes[i]) against the
// path tracer's (independent pixels): within 4 combined standard errors plus a one-sided bias allowance, lower by
// low_allowance or higher by high_allowance of the path tracer's value. Prints a line per region.
inline void expect_regions_agree(const Film& path_film, const std::vector<RunningStatistics>& over_passes,
                                 const std::vector<Region>& regions, double low_allowance, double high_allowance,
                                 const char* what) {
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const double p = region_mean(path_film, regions[i]), sp = region_standard_error(path_film, regions[i]);
    const double q = over_passes[i].mean(), sq = over_passes[i].standard_error();
    ASSERT_GT(sp, 0.0) << regions[i].name;
    ASSERT_GT(sq, 0.0) << regions[i].name;
    const double sigma = std::sqrt(sp * sp + sq * sq);
    const double low = 4.0 * sigma + low_allowance * p, high = 4.0 * sigma + high_allowance * p;
    std::printf("%-12s %4zu px  path %9.4f +- %7.4f  %s %9.4f +- %7.4f  diff %+6.2f sigma %+6.2f %% (+- %.2f %%)  "
                "allowed -%.1f %% .. +%.1f %%\n",
                regions[i].name.c_str(), regions[i].pixels.size(), p, sp, what, q, sq, (q - p) / sigma,
                100.0 * (q - p) / p, 100.0 * sigma / p, 100.0 * low / p, 100.0 * high / p);
    EXPECT_GT(q, p - low) << regions[i].name << ": " << what << " " << q << " vs path " << p;
    EXPECT_LT(q, p + high) << regions[i].name << ": " << what << " " << q << " vs path " << p;
  }
}

// A sample at wavelength l adds w to Y through y-bar(l) and w / step to its bin, so the bins sum to w K_m times
// the mean of y-bar over the bin: per pixel |K_m sum_b S_b integral_b y-bar - Y| <= K_m sum_b S_b step (max_b y-bar
// - min_b y-bar). Checks that bound on every lit pixel, that the bound is below 5 % of Y (so a layer off by a
// factor or by a few bins fails), and that most pixels are lit; prints the worst figures.
inline void expect_spectral_layer_integrates_to_y(const Film& f, const SpectralBinning& bins, const char* what) {
  std::vector<double> ybar_integral, ybar_range;
  for (std::size_t b = 0; b < bins.bin_count(); ++b) {
    const double lo = bins.lower_edge_nm(b), hi = bins.upper_edge_nm(b);
    ybar_integral.push_back(integrate(cie_y_bar(), lo, hi));
    double mn = 1e300, mx = -1e300;
    for (int i = 0; i <= 100; ++i) {
      const double v = cie_y_bar()(lo + (hi - lo) * i / 100.0);
      mn = std::min(mn, v), mx = std::max(mx, v);
    }
    ybar_range.push_back(mx - mn);
  }
  double worst = 0.0, worst_bound = 0.0;
  int lit = 0, outside = 0, loose = 0, negative = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      double sum = 0.0, bound = 0.0;
      for (std::size_t b = 0; b < bins.bin_count(); ++b) {
        const double v = f.spectral(x, y, b);
        negative += v < 0.0;
        sum += kKm * v * ybar_integral[b];
        bound += kKm * v * bins.step_nm() * ybar_range[b];
      }
      const double Y = y_of(f, x, y);
      if (Y <= 0.0) continue;
      ++lit;
      worst = std::max(worst, std::abs(sum - Y) / Y), worst_bound = std::max(worst_bound, bound / Y);
      outside += std::abs(sum - Y) > bound + 1e-5 * Y;
      loose += bound > 0.05 * Y;
    }
  std::printf("%s spectral sum against Y: worst relative difference %.3g, worst bound %.3g (%d lit pixels)\n", what,
              worst, worst_bound, lit);
  EXPECT_EQ(negative, 0) << "negative spectral bins";
  EXPECT_EQ(outside, 0) << "pixels whose spectral sum misses Y by more than the binning bound";
  EXPECT_EQ(loose, 0) << "pixels whose binning bound exceeds 5 % of Y";
  EXPECT_GT(lit, f.width() * f.height() / 2);
}

}  // namespace candela::test
