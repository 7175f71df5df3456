// Sampling a sphere light from a point on its own surface (a path vertex on an emissive sphere's wall, seen from
// inside). Regression: such a point is a float rounding of the surface point, outside the sphere about as often as
// inside; from "outside" the visible cone reached 90 degrees and every sample was the reference point itself (the
// nearer intersection), so the rest of the sphere, all such a point sees, was never sampled by next-event
// estimation although the pdf said it was. A closed emissive sphere of reflectance 0.5 read 1.84 instead of 2 (see
// tests/integrators/extreme_cases_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "geometry/geometry_scene.h"
#include "geometry/shape_sampling.h"
#include "geometry/surface_point.h"
#include "support/test_random.h"
#include "test_support.h"

namespace candela {
namespace {

// From a point on the sphere the rest of the sphere fills the inward hemisphere: Omega = E[1 / pdf] = 2 pi, and
// no sample lies at the reference point (a cap of radius 1e-4 r holds 2.5e-9 of the area: none of 51 200 samples).
TEST(geometry_SphereSurfaceSampling, FromItsOwnSurfaceSamplesTheFarSide) {
  for (const Sphere sphere : {Sphere{{0.5f, -1.0f, 2.0f}, 0.8f}, Sphere{{1000, 0, 0}, 1.0f}, Sphere{{0, 0, 0}, 1.0f}}) {
    GeometryScene scene;
    const auto id = scene.add_sphere(sphere);
    scene.commit();
    testing::Rng rng(31);
    test::MeanEstimator omega;
    int outside = 0, at_ref = 0;
    for (int p = 0; p < 800; ++p) {
      const glm::vec3 ref = sphere_point(sphere, glm::dvec3(rng.direction())).position;
      const double d = glm::length(glm::dvec3(ref) - glm::dvec3(sphere.center));
      if (d > sphere.radius) ++outside;
      for (int i = 0; i < 64; ++i) {
        const auto s = scene.sample_shape(id, ref, rng.uniform2());
        if (!s) {
          omega.add(0.0);
          continue;
        }
        if (glm::length(glm::dvec3(s->position) - glm::dvec3(ref)) < 1e-4 * sphere.radius) ++at_ref;
        omega.add(1.0 / s->pdf_solid_angle);
      }
    }
    std::printf("[ figures  ] sphere r %g: %d of 800 surface points round outside; Omega %.5f +- %.2g (2 pi %.5f); "
                "%d samples at the reference point\n",
                sphere.radius, outside, omega.mean(), omega.standard_error(), 2 * std::numbers::pi, at_ref);
    EXPECT_GT(outside, 0);  // the case the fix is for occurs
    EXPECT_EQ(at_ref, 0);
    EXPECT_LT(std::abs(omega.mean() - 2 * std::numbers::pi), 4.0 * omega.standard_error());
  }
}

// Points a little off the surface, beyond the rounding, keep cone sampling: from 1e-4 r outside the cone's solid
// angle 2 pi (1 - cos theta_max) is just below 2 pi.
TEST(geometry_SphereSurfaceSampling, JustOutsideKeepsTheCone) {
  const Sphere sphere{{0, 0, 0}, 1.0f};
  const glm::vec3 ref(0.0f, 1.0001f, 0.0f);
  const double d = static_cast<double>(1.0001f);
  const double exact = 2 * std::numbers::pi * (1.0 - std::sqrt(1.0 - 1.0 / (d * d)));
  EXPECT_NEAR(sphere_solid_angle(sphere, ref), exact, 1e-9 * exact);
}

}  // namespace
}  // namespace candela
