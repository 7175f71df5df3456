// Sampling: Monte Carlo estimates against exactly known areas and solid
// angles (within 4 standard errors), uniformity checks, and agreement of the
// pdf functions with the densities the samplers return.

#include "geometry/shape_sampling.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geometry/geometry_scene.h"
#include "support/test_random.h"
#include "test_support.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kSamples = 200000;

// |estimate - exact| <= 4 sigma, with a floor for zero-variance estimators.
void expect_within_4_sigma(const test::MeanEstimator& s, double exact, const char* what) {
  const double allowed = 4.0 * s.standard_error() + 1e-6 * std::abs(exact);
  EXPECT_NEAR(s.mean(), exact, allowed) << what << " (se " << s.standard_error() << ")";
}

// Solid angle of the triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double triangle_solid_angle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  const double numerator = std::abs(glm::dot(a, glm::cross(b, c)));
  const double denominator = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

TEST(geometry_ShapeSampling, WarpsStayInTheirDomains) {
  testing::Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    const glm::vec2 u = rng.uniform2();
    EXPECT_LE(glm::length(sample_concentric_disk(u)), 1.0f + 1e-6f);
    const glm::vec3 b = sample_uniform_triangle(u);
    EXPECT_GE(b.x, 0.0f);
    EXPECT_GE(b.y, 0.0f);
    EXPECT_GE(b.z, -1e-7f);
    EXPECT_NEAR(glm::length(sample_uniform_sphere(u)), 1.0f, 1e-6f);
  }
  EXPECT_EQ(sample_concentric_disk({0.5f, 0.5f}), glm::vec2(0.0f));
}

struct AreaCase {
  const char* name;
  Shape shape;
  double exact_area;
  glm::dvec3 exact_centroid;
  double exact_second_moment;  // E|p - centroid|^2 under uniform area sampling
};

TEST(geometry_ShapeSampling, AreaSamplersAreUniformWithExactPdf) {
  const glm::dvec3 c(1.0, -2.0, 0.5);
  const glm::vec3 e1(2.0f, 0.0f, 1.0f), e2(0.0f, 3.0f, 0.0f);
  const double l1 = glm::length(glm::dvec3(e1)), l2 = 3.0;
  // A mesh of two triangles of different sizes in different planes.
  TriangleMesh mesh{{{0, 0, 0}, {4, 0, 0}, {0, 1, 0}, {0, 0, 3}, {0, 2, 3}}, {0, 1, 2, 0, 3, 4}, {}, {}};
  // Centroids (0,0,0)+(4,0,0)+(0,1,0) /3 and (0,0,0)+(0,0,3)+(0,2,3) /3; areas 2 and 3.
  const glm::dvec3 g0(4.0 / 3.0, 1.0 / 3.0, 0.0), g1(0.0, 2.0 / 3.0, 2.0);
  const glm::dvec3 mesh_centroid = (2.0 * g0 + 3.0 * g1) / 5.0;
  const std::vector<AreaCase> cases = {
      // Rectangle: second moment (l1^2 + l2^2) / 12 for perpendicular edges.
      {"rectangle", Rectangle{glm::vec3(c), e1, e2}, l1 * l2, c + 0.5 * glm::dvec3(e1) + 0.5 * glm::dvec3(e2),
       (l1 * l1 + l2 * l2) / 12.0},
      // Disk: r^2 / 2.
      {"disk", Disk{glm::vec3(c), {1, 2, -0.5f}, 1.5f}, kPi * 2.25, c, 2.25 / 2.0},
      // Sphere: r^2 on the surface.
      {"sphere", Sphere{glm::vec3(c), 0.75f}, 4.0 * kPi * 0.5625, c, 0.5625},
      {"mesh", mesh, 5.0, mesh_centroid, -1.0},
  };
  std::uint32_t seed = 10;
  for (const AreaCase& ac : cases) {
    GeometryScene scene;
    std::uint32_t id = 0;
    std::visit(
        [&](const auto& s) {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, Rectangle>) id = scene.add_rectangle(s);
          if constexpr (std::is_same_v<S, Disk>) id = scene.add_disk(s);
          if constexpr (std::is_same_v<S, Sphere>) id = scene.add_sphere(s);
          if constexpr (std::is_same_v<S, TriangleMesh>) id = scene.add_mesh(s);
        },
        ac.shape);
    scene.commit();
    EXPECT_NEAR(scene.shape_area(id), ac.exact_area, 1e-9 * ac.exact_area) << ac.name;
    testing::Rng rng(++seed);
    test::MeanEstimator area, cx, cy, cz, second, tri0;
    for (int i = 0; i < kSamples; ++i) {
      const AreaSample s = scene.sample_shape_area(id, rng.uniform2());
      area.add(1.0 / s.pdf_area);
      const glm::dvec3 p(s.position);
      cx.add(p.x);
      cy.add(p.y);
      cz.add(p.z);
      if (ac.exact_second_moment >= 0.0) second.add(glm::dot(p - ac.exact_centroid, p - ac.exact_centroid));
      tri0.add(s.primitive_index == 0 ? 1.0 : 0.0);
      EXPECT_NEAR(glm::length(s.normal), 1.0f, 1e-6f);
    }
    expect_within_4_sigma(area, ac.exact_area, ac.name);
    expect_within_4_sigma(cx, ac.exact_centroid.x, ac.name);
    expect_within_4_sigma(cy, ac.exact_centroid.y, ac.name);
    expect_within_4_sigma(cz, ac.exact_centroid.z, ac.name);
    if (ac.exact_second_moment >= 0.0) expect_within_4_sigma(second, ac.exact_second_moment, ac.name);
    // Meshes: the triangles are chosen in proportion to area (2 of 5).
    if (std::holds_alternative<TriangleMesh>(ac.shape)) expect_within_4_sigma(tri0, 0.4, "mesh triangle 0");
  }
}

TEST(geometry_ShapeSampling, SamplesLieOnTheirShapes) {
  testing::Rng rng(3);
  const Disk disk{{1, 2, 3}, {0.3f, -0.4f, 1.0f}, 2.0f};
  const Sphere sphere{{-1, 0, 2}, 0.5f};
  const Rectangle rect{{0, 0, 0}, {1, 1, 0}, {0, 0, 2}};
  for (int i = 0; i < 10000; ++i) {
    const AreaSample d = sample_area(disk, rng.uniform2());
    const glm::dvec3 rel = glm::dvec3(d.position) - glm::dvec3(disk.center);
    EXPECT_LE(std::abs(glm::dot(rel, disk.unit_normal())), d.position_error);
    EXPECT_LE(glm::length(rel), 2.0 + 1e-6);
    const AreaSample s = sample_area(sphere, rng.uniform2());
    EXPECT_LE(std::abs(glm::length(glm::dvec3(s.position) - glm::dvec3(sphere.center)) - 0.5),
              s.position_error);
    const AreaSample r = sample_area(rect, rng.uniform2());
    EXPECT_LE(std::abs(glm::dot(glm::dvec3(r.position), glm::dvec3(rect.normal()))), r.position_error);
  }
}

TEST(geometry_ShapeSampling, SphereSolidAngleFromOutside) {
  const Sphere sphere{{0.5f, -1.0f, 2.0f}, 0.8f};
  GeometryScene scene;
  const auto id = scene.add_sphere(sphere);
  scene.commit();
  const glm::vec3 refs[] = {{3, 1, -2}, {0.5f, -1.0f, 2.9f}, {1000, 0, 0}};
  std::uint32_t seed = 20;
  for (const glm::vec3& ref : refs) {
    const double d = glm::length(glm::dvec3(sphere.center) - glm::dvec3(ref));
    const double r = sphere.radius;
    const double cos_max = std::sqrt(1.0 - r * r / (d * d));
    const double exact = 2.0 * kPi * (1.0 - cos_max);
    EXPECT_NEAR(sphere_solid_angle(sphere, ref), exact, 1e-12 + 1e-9 * exact);
    testing::Rng rng(++seed);
    // Omega = E[1 / pdf]; and E[f / pdf] for f = cos^4 of the angle to the
    // axis, whose exact integral over the cone is 2 pi (1 - cos^5 theta_max) / 5.
    test::MeanEstimator omega, moment;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(sphere.center) - glm::dvec3(ref));
    int bad = 0;
    for (int i = 0; i < kSamples; ++i) {
      const auto s = scene.sample_shape(id, ref, rng.uniform2());
      ASSERT_TRUE(s);
      omega.add(1.0 / s->pdf_solid_angle);
      const glm::dvec3 w = glm::normalize(glm::dvec3(s->position) - glm::dvec3(ref));
      const double ct = glm::dot(w, axis);
      moment.add(std::pow(ct, 4) / s->pdf_solid_angle);
      // On the sphere, on the side facing ref, and the first hit along its direction.
      if (std::abs(glm::length(glm::dvec3(s->position) - glm::dvec3(sphere.center)) - r) >
              s->position_error ||
          glm::dot(s->normal, glm::vec3(glm::dvec3(ref) - glm::dvec3(s->position))) < -1e-4f) {
        ++bad;
      }
      EXPECT_NEAR(scene.shape_pdf(id, ref, s->position, s->normal), s->pdf_solid_angle,
                  1e-5f * s->pdf_solid_angle);
    }
    EXPECT_EQ(bad, 0);
    expect_within_4_sigma(omega, exact, "sphere solid angle");
    expect_within_4_sigma(moment, 2.0 * kPi * (1.0 - std::pow(cos_max, 5)) / 5.0, "cos^4 moment");
  }
}

TEST(geometry_ShapeSampling, SphereConeSamplesAreTheFirstHitsOfTheirDirections) {
  const Sphere sphere{{0, 0, 0}, 1.0f};
  GeometryScene scene;
  const auto id = scene.add_sphere(sphere);
  scene.commit();
  const glm::vec3 ref(0.3f, 2.5f, -0.4f);
  testing::Rng rng(5);
  for (int i = 0; i < 20000; ++i) {
    const auto s = scene.sample_shape(id, ref, rng.uniform2());
    ASSERT_TRUE(s);
    const glm::vec3 w = glm::normalize(s->position - ref);
    const auto h = scene.intersect(Ray{ref, w});
    if (!h) {
      // Only at the silhouette, where the direction grazes the sphere.
      EXPECT_LT(std::abs(glm::dot(s->normal, w)), 1e-3f);
      continue;
    }
    EXPECT_LT(glm::length(h->position - s->position), 1e-3f) << i;
  }
}

TEST(geometry_ShapeSampling, SphereFromInsideUsesAreaSampling) {
  const Sphere sphere{{0, 0, 0}, 2.0f};
  GeometryScene scene;
  const auto id = scene.add_sphere(sphere);
  scene.commit();
  const glm::vec3 ref(0.5f, -0.3f, 0.9f);
  testing::Rng rng(6);
  test::MeanEstimator omega;
  for (int i = 0; i < kSamples; ++i) {
    const auto s = scene.sample_shape(id, ref, rng.uniform2());
    ASSERT_TRUE(s);
    omega.add(1.0 / s->pdf_solid_angle);
    EXPECT_NEAR(scene.shape_pdf(id, ref, s->position, s->normal), s->pdf_solid_angle,
                1e-5f * s->pdf_solid_angle);
  }
  // Every direction from inside sees the sphere once: 4 pi.
  expect_within_4_sigma(omega, 4.0 * kPi, "sphere from inside");
  EXPECT_DOUBLE_EQ(sphere_solid_angle(sphere, ref), 4.0 * kPi);
}

TEST(geometry_ShapeSampling, PlanarSolidAnglesMatchClosedForms) {
  std::uint32_t seed = 40;
  // Rectangle: two triangles' solid angles.
  {
    const Rectangle rect{{-0.5f, -1.0f, 2.0f}, {2.0f, 0.0f, 0.5f}, {0.0f, 1.5f, 0.0f}};
    GeometryScene scene;
    const auto id = scene.add_rectangle(rect);
    scene.commit();
    const glm::vec3 ref(0.2f, 0.1f, -0.3f);
    const glm::dvec3 a = glm::dvec3(rect.corner) - glm::dvec3(ref);
    const glm::dvec3 b = a + glm::dvec3(rect.edge1), d = a + glm::dvec3(rect.edge2);
    const glm::dvec3 c = b + glm::dvec3(rect.edge2);
    const double exact = triangle_solid_angle(a, b, c) + triangle_solid_angle(a, c, d);
    testing::Rng rng(++seed);
    test::MeanEstimator omega;
    for (int i = 0; i < kSamples; ++i) {
      const auto s = scene.sample_shape(id, ref, rng.uniform2());
      ASSERT_TRUE(s);
      omega.add(1.0 / s->pdf_solid_angle);
      EXPECT_NEAR(scene.shape_pdf(id, ref, s->position, s->normal), s->pdf_solid_angle,
                  1e-5f * s->pdf_solid_angle);
    }
    expect_within_4_sigma(omega, exact, "rectangle solid angle");
  }
  // Disk seen on its axis: 2 pi (1 - h / sqrt(h^2 + R^2)).
  {
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, -0.6f, 1.0f));
    const Disk disk{{1, 1, 1}, n, 1.3f};
    GeometryScene scene;
    const auto id = scene.add_disk(disk);
    scene.commit();
    const float h = 0.7f;
    const glm::vec3 ref = disk.center - h * n;  // behind: two-sided
    const double hd = glm::length(glm::dvec3(ref) - glm::dvec3(disk.center));
    const double exact = 2.0 * kPi * (1.0 - hd / std::sqrt(hd * hd + 1.69));
    testing::Rng rng(++seed);
    test::MeanEstimator omega;
    for (int i = 0; i < kSamples; ++i) {
      const auto s = scene.sample_shape(id, ref, rng.uniform2());
      ASSERT_TRUE(s);
      omega.add(1.0 / s->pdf_solid_angle);
      EXPECT_NEAR(scene.shape_pdf(id, ref, s->position, s->normal), s->pdf_solid_angle,
                  1e-5f * s->pdf_solid_angle);
    }
    expect_within_4_sigma(omega, exact, "disk solid angle");
  }
  // A mesh: sum of its triangles' solid angles (not overlapping from ref).
  {
    TriangleMesh mesh{{{1, -1, 2}, {2, 1, 2.5f}, {-1, 0.5f, 3}, {-2, -2, 2}}, {0, 1, 2, 0, 2, 3}, {}, {}};
    GeometryScene scene;
    const auto id = scene.add_mesh(mesh);
    scene.commit();
    const glm::vec3 ref(0.1f, -0.2f, 0.0f);
    double exact = 0.0;
    for (int t = 0; t < 2; ++t) {
      const auto v = [&](int k) {
        return glm::dvec3(mesh.positions[mesh.indices[static_cast<std::size_t>(3 * t + k)]]) - glm::dvec3(ref);
      };
      exact += triangle_solid_angle(v(0), v(1), v(2));
    }
    testing::Rng rng(++seed);
    test::MeanEstimator omega;
    for (int i = 0; i < kSamples; ++i) {
      const auto s = scene.sample_shape(id, ref, rng.uniform2());
      ASSERT_TRUE(s);
      omega.add(1.0 / s->pdf_solid_angle);
      EXPECT_NEAR(scene.shape_pdf(id, ref, s->position, s->normal), s->pdf_solid_angle,
                  1e-5f * s->pdf_solid_angle);
    }
    expect_within_4_sigma(omega, exact, "mesh solid angle");
  }
}

TEST(geometry_ShapeSampling, AreaToSolidAngleConversion) {
  // pdf_area dist^2 / |cos|: point at distance 2, normal at 60 degrees.
  const glm::vec3 n(0.0f, std::sqrt(3.0f) / 2.0f, 0.5f);
  EXPECT_NEAR(area_to_solid_angle_pdf(0.25f, {0, 0, 2}, {0, 0, 0}, n), 0.25f * 4.0f / 0.5f, 1e-6f);
  EXPECT_NEAR(area_to_solid_angle_pdf(0.25f, {0, 0, -2}, {0, 0, 0}, n), 2.0f, 1e-6f);  // back side
  EXPECT_EQ(area_to_solid_angle_pdf(1.0f, {0, 0, 0}, {0, 0, 0}, n), 0.0f);              // coincident
  EXPECT_EQ(area_to_solid_angle_pdf(1.0f, {1, 0, 0}, {0, 0, 0}, {0, 0, 1}), 0.0f);      // edge-on
  // Edge-on samples are rejected rather than given infinite density.
  const Rectangle rect{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(sample_solid_angle(rect, {0.5f, 0.5f, 0.0f}, {0.3f, 0.3f}));
}

}  // namespace
}  // namespace candela
