// The photon integrator's images against the path tracer's on the Cornell box
// (scenes/cornell-box.json at 48x48), region by region.
//
// Error bars. The path tracer's pixels are independent, so a region mean's
// variance is the sum of its pixels' variances over N^2. The photon
// integrator's pixels of one pass share one photon map (and one set of
// wavelengths), so their errors are correlated and per-pixel standard errors
// would understate a region's: each pass is rendered into its own film (one
// sample per pixel, its own seed), and a region's standard error is the
// spread of its per-pass means over the independent passes.

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "integrators/cornell_image_support.h"
#include "integrators/integrator_plan.h"
#include "integrators/photon_integrator.h"
#include "integrators/running_statistics.h"
#include "photometry/photometric_constants.h"
#include "scenes/scene_loader.h"
#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"

namespace candela {
namespace {

using test::Cornell;
using test::Region;
using test::region_mean;
using test::region_standard_error;
using test::render_settings;
using test::y_of;

constexpr int kSize = 32;

Cornell load_cornell() { return test::load_cornell(kSize); }

IntegratorSettings photon_settings(const SceneDescription& d) {
  IntegratorSettings s;
  s.kind = IntegratorKind::photon;
  s.photon.max_depth = d.render.max_depth;
  return s;
}

// Regions: the 4x4 blocks, the surfaces, the whole image. Tolerance 4 combined standard errors plus a bias
// allowance that is one-sided, as the bias is:
//  * Photon lower by up to 6.5 %. The density estimate's disk (k = 50 of ~150k stored photons per pass: r about
//    1.4 cm, under the 2.4 cm cap) reaches past the edge of a wall, where no photons are, so within about r of
//    every edge and corner the global map reads low (down to about half at the edge); the normal test keeps the
//    adjacent wall's photons out, so nothing reads high. Through final gathering that deficit enters the indirect
//    part of every pixel: about (edge band area / area) x (mean deficit) x (indirect fraction), ~1 %, and more
//    where the gather points lie near edges. Measured with 768 passes against 8192 spp (all 23 regions lower;
//    relative difference, sigma in brackets): blocks -0.4 .. -2.5 % (-0.5 .. -6 sigma), the dark block beside
//    the short box's base -4.4 % (-4.9 sigma, sigma 0.9 %), ceiling -3.3 % (-1.5 sigma), back wall -0.80 %,
//    floor -1.22 %, green wall -1.19 %, red wall -0.04 %, blocks -1.74 % and -2.00 %. The allowance is the
//    largest, 4.4 %, plus 2.5 of its standard errors: 6.5 %.
//  * Photon higher by up to 1 %: the camera path's gather point adds its own bounces to the photons' (up to
//    max_depth 16 each), the path tracer stops at 16; the light beyond 16 bounces is below rho^16 ~ 0.3 % here.
//    The rest covers the precision of the measurement above (0.2 .. 0.5 % per region).
// At 64 passes the tolerances are -9 .. -20 % and +4 .. +15 % (the ceiling, next to the light's edge, -36 / +31 %;
// the whole image -11.6 / +6.1 %): missing indirect light (a third of most regions, more in the shadows) or a
// global map off by a factor of 2 fails; the printed table shows what each region allows.
TEST(PhotonRender, CornellBoxRegionsAgreeWithThePathTracer) {
  const Cornell c = load_cornell();
  const auto all = test::cornell_regions(c, kSize);
  for (const auto& r : all) ASSERT_GT(r.pixels.size(), 40u) << r.name;
  // The path tracer: pixels independent.
  IntegratorSettings path_settings;
  path_settings.kind = IntegratorKind::path;
  path_settings.path.max_depth = c.description.render.max_depth;
  const auto path = make_integrator(*c.scene, path_settings, plan_integrator(*c.scene, path_settings));
  ASSERT_EQ(path->name(), "path");
  Film path_film(kSize, kSize);
  path->render(c.camera, render_settings(512, 11), path_film, {});
  // The photon integrator: one film per pass, each with its own seed.
  const IntegratorSettings ps = photon_settings(c.description);
  const auto photon = make_integrator(*c.scene, ps, plan_integrator(*c.scene, ps));
  ASSERT_EQ(photon->name(), "photon");
  constexpr int kPasses = 64;
  std::vector<RunningStatistics> over_passes(all.size());
  for (int pass = 0; pass < kPasses; ++pass) {
    Film f(kSize, kSize);
    photon->render(c.camera, render_settings(1, 100 + pass), f, {});
    for (std::size_t i = 0; i < all.size(); ++i) over_passes[i].add(region_mean(f, all[i]));
  }
  constexpr double kLowAllowance = 0.065, kHighAllowance = 0.01;
  test::expect_regions_agree(path_film, over_passes, all, kLowAllowance, kHighAllowance, "photon");
}

// (a) The spectral layer of a photon render integrates to its own Y. A sample at wavelength l adds w to Y via
// y-bar(l) and w / step to its bin; the bins sum to w K_m times the mean of y-bar over the bin. So per pixel
// |K_m sum_b S_b integral_b y-bar - Y| <= K_m sum_b S_b step (max_b y-bar - min_b y-bar), the bound checked
// (plus float rounding); the bound itself is below 5 % of Y with 1 nm bins (measured: worst 3.7 %, the worst actual
// difference 1.0 %), so a spectral layer off by a factor or by a few bins fails.
TEST(PhotonRender, SpectralLayerIntegratesToY) {
  const Cornell c = load_cornell();
  const IntegratorSettings ps = photon_settings(c.description);
  const auto photon = make_integrator(*c.scene, ps, plan_integrator(*c.scene, ps));
  const SpectralBinning bins(360.0, 830.0, 1.0);
  Film f(kSize, kSize, bins);
  photon->render(c.camera, render_settings(3, 21), f, {});
  test::expect_spectral_layer_integrates_to_y(f, bins, "photon");
}

// (b) The photon image is a function of the seed alone: 1 and 2 threads give the same bits; another seed differs.
TEST(PhotonRender, DeterministicWhateverTheThreadCount) {
  const Cornell c = load_cornell();
  const IntegratorSettings ps = photon_settings(c.description);
  const auto photon = make_integrator(*c.scene, ps, plan_integrator(*c.scene, ps));
  Film a(kSize, kSize), b(kSize, kSize), d(kSize, kSize);
  photon->render(c.camera, render_settings(2, 7, 1), a, {});
  photon->render(c.camera, render_settings(2, 7, 2), b, {});
  photon->render(c.camera, render_settings(2, 8, 2), d, {});
  int differ = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      ASSERT_EQ(y_of(a, x, y), y_of(b, x, y)) << x << "," << y;
      differ += y_of(a, x, y) != y_of(d, x, y);
    }
  EXPECT_GT(differ, kSize * kSize / 2);
}

// (c) The default plan for the Cornell box: auto takes the path tracer; photon leaves the caustic map out (no
// specular surface) and builds the global map, and reports only the global map's parameters.
TEST(PhotonRender, CornellBoxPlan) {
  const Cornell c = load_cornell();
  IntegratorSettings automatic;
  automatic.photon.max_depth = c.description.render.max_depth;
  EXPECT_EQ(plan_integrator(*c.scene, automatic).kind, IntegratorKind::path);
  const IntegratorSettings ps = photon_settings(c.description);
  const IntegratorPlan plan = plan_integrator(*c.scene, ps);
  EXPECT_EQ(plan.kind, IntegratorKind::photon);
  EXPECT_FALSE(plan.caustic_map);
  EXPECT_NE(plan.caustic_reason.find("no specular"), std::string::npos) << plan.caustic_reason;
  EXPECT_TRUE(plan.global_map) << plan.global_reason;
  const auto photon = make_integrator(*c.scene, ps, plan);
  bool global_photons = false, caustic_photons = false;
  for (const auto& p : photon->parameters()) {
    global_photons |= p.name == "global_photons_per_pass" && p.value == "50000";
    caustic_photons |= p.name != "caustic_map" && p.name.find("caustic") != std::string::npos;
    if (p.name == "caustic_map") {
      EXPECT_EQ(p.value, "no");
    }
    if (p.name == "global_map") {
      EXPECT_EQ(p.value, "yes");
    }
  }
  EXPECT_TRUE(global_photons);
  EXPECT_FALSE(caustic_photons);
}

}  // namespace
}  // namespace candela
