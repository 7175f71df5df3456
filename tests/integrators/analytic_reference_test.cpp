#include <gtest/gtest.h>

#include <cmath>

#include "integrators/analytic_caustics.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// The shipped analytic scenes carry their exact values as the probes' "reference" (which `candela measure` and
// `candela converge` compare with); the figure in the file must be the one derived in analytic_caustics.h, to the
// 6 significant digits it is written with.
void expect_reference(const std::string& file, double exact) {
  const SceneDescription d = load_scene_file(std::string(CANDELA_SOURCE_DIR) + "/scenes/analytic/" + file);
  ASSERT_EQ(d.probes.size(), 1u) << file;
  ASSERT_TRUE(d.probes[0].reference.has_value()) << file;
  EXPECT_LT(std::abs(*d.probes[0].reference - exact), 5e-6 * exact) << file << ": " << *d.probes[0].reference << " vs " << exact;
  EXPECT_FALSE(d.probes[0].reference_source.empty()) << file;
}

TEST(AnalyticReference, SpotInMirrorFileAgreesWithTheExactValue) {
  expect_reference("spot-in-mirror.json", test::spot_in_mirror_exact());
}

TEST(AnalyticReference, SpotThroughSlabFileAgreesWithTheExactValue) {
  expect_reference("spot-through-slab.json", test::spot_through_slab_exact());
}

}  // namespace
}  // namespace candela
