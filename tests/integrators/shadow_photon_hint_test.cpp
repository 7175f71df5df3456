// The lecture's shadow photons on the Cornell box: how many shadow rays they
// save and what the approximation costs, against the same render (same seed,
// same passes, same random numbers) with every shadow ray cast.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "integrators/photon_integrator.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Rendered {
  Film film;
  RenderStats stats;
};

Rendered render(const Scene& scene, const Camera& camera, bool shadow_photons) {
  PhotonMapSettings s;
  s.max_depth = 5;
  s.shadow_photons = shadow_photons;
  const PhotonIntegrator integrator(scene, s, false, true);
  RenderSettingsResolved r;
  r.spp = 4;
  r.seed = 9;
  Rendered out{Film(camera.width(), camera.height()), {}};
  out.stats = integrator.render(camera, r, out.film, {});
  return out;
}

TEST(ShadowPhotonHint, SavesShadowRaysOnTheCornellBoxAtASmallCost) {
  const SceneDescription d = parse_scene(read(std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json"), "cornell-box.json");
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 64, 64);
  const Rendered exact = render(*scene, camera, false), hinted = render(*scene, camera, true);
  EXPECT_EQ(exact.stats.rays.shadow_skipped, 0u);
  const double decided = static_cast<double>(hinted.stats.rays.shadow_skipped);
  const double fraction = decided / (decided + static_cast<double>(hinted.stats.rays.shadow));
  // Same random numbers: the images differ only where a hint was wrong.
  double sum_exact = 0.0, sum_hinted = 0.0, sum_abs = 0.0, sum_se2 = 0.0;
  int changed = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      double a[3], b[3];
      exact.film.xyz(x, y, a);
      hinted.film.xyz(x, y, b);
      sum_exact += a[1], sum_hinted += b[1], sum_abs += std::abs(a[1] - b[1]);
      changed += a[1] != b[1];
      sum_se2 += std::pow(exact.film.y_standard_error(x, y), 2);
    }
  const double mean_shift = (sum_hinted - sum_exact) / sum_exact;
  const double noise = std::sqrt(sum_se2) / sum_exact;  // the image mean's own relative noise (pixels independent)
  std::printf("shadow photons: %.1f %% of next-event visibilities decided without a ray; image mean %+.3f %% "
              "(mean |pixel difference| %.3f %% of the mean; %d of 4096 pixels changed); the image mean's own noise "
              "%.3f %%\n",
              100.0 * fraction, 100.0 * mean_shift, 100.0 * sum_abs / sum_exact, changed, 100.0 * noise);
  EXPECT_GT(fraction, 0.5);  // the box is mostly fully lit or fully shadowed
  // Measured: +0.005 % with 7 pixels changed. Bounds with a margin, far below the estimate's own noise:
  EXPECT_LT(std::abs(mean_shift), 1e-3);
  EXPECT_LT(std::abs(mean_shift), 0.1 * noise);
  EXPECT_LT(changed, 41);  // 1 % of the pixels
}

}  // namespace
}  // namespace candela
