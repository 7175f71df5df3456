// The memory estimates the pre-flight check uses (app/memory_check.h) against
// what the components hold: SPPM's pass working set, measured by the
// integrator, and a photon map's stored photons.

#include <gtest/gtest.h>

#include "integrators/cornell_image_support.h"
#include "integrators/film.h"
#include "integrators/photon_tracer.h"
#include "integrators/sppm_integrator.h"

namespace candela {
namespace {

TEST(MemoryEstimate, SppmImagePassMatchesWhatThePassHolds) {
  const test::Cornell box = test::load_cornell(48);
  SppmSettings s;
  s.photons = 20000;
  const SppmIntegrator integrator(*box.scene, s);
  Film film(48, 48);
  integrator.render(box.camera, test::render_settings(2, 7), film, {});
  const SppmPassMemory m = integrator.last_pass_memory();
  const double measured = static_cast<double>(m.total()) / (48.0 * 48.0);
  const double estimate = static_cast<double>(SppmIntegrator::image_bytes_per_pixel());
  // The per-pixel arrays are exact; the grid's share depends on its table: within 15 % (measured here: 200 B estimated, 197.8 B held).
  EXPECT_NEAR(estimate / measured, 1.0, 0.15) << "estimate " << estimate << " B, measured " << measured << " B a pixel";
}

TEST(MemoryEstimate, PhotonMapBytesAreTwoPhotonsPerEmittedPhoton) {
  EXPECT_EQ(sizeof(Photon), 32u);
  EXPECT_EQ(photon_map_bytes(0), 0u);
  EXPECT_EQ(photon_map_bytes(50000), 50000u * 64u);
  EXPECT_EQ(photon_map_bytes(std::uint64_t{1} << 33), std::uint64_t{1} << 39);  // 512 GiB: no overflow
}

}  // namespace
}  // namespace candela
