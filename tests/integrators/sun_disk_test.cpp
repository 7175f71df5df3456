// A directional light with an angular diameter is a disk at infinity of
// luminance L_v = E_v / (pi sin^2 alpha) (alpha the half angle): rays that
// leave the scene see it, so a mirror reflects it, and a glossy surface gets
// its highlight from next-event estimation and BSDF sampling together (MIS).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>

#include "geometry/frame.h"
#include "integrators/path_tracer.h"
#include "integrators/renderer.h"
#include "photometry/photometry.h"
#include "scenes/scene_loader.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// The disk's luminance from its illuminance on a plane facing it: E = L pi sin^2(alpha).
double disk_luminance(double illuminance_lx, double diameter_deg) {
  const double s = std::sin(0.5 * diameter_deg * kDeg);
  return illuminance_lx / (kPi * s * s);
}

std::string vec(const glm::dvec3& v) {
  char b[128];
  std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", v.x, v.y, v.z);
  return b;
}

// A direction in the xy plane at angle_deg from +y toward +x.
glm::dvec3 in_plane(double angle_deg) { return {std::sin(angle_deg * kDeg), std::cos(angle_deg * kDeg), 0.0}; }

// Renders a 3 x 3 image with a 0.5 deg field of view and returns the luminance
// and standard error of each pixel.
struct Image {
  double y[3][3], sigma[3][3];
};

Image render_view(const std::string& json, int spp) {
  const SceneDescription d = parse_scene(json, "sun.json");
  const auto scene = Scene::build(d);
  const auto& c = *d.camera;
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, 3, 3);
  Film film(3, 3);
  RenderSettingsResolved s;
  s.spp = spp;
  s.tracer.max_depth = 4;
  s.seed = 5;
  s.threads = 2;
  render_image(*scene, camera, s, film, {});
  Image im{};
  for (int py = 0; py < 3; ++py)
    for (int px = 0; px < 3; ++px) {
      double xyz[3];
      film.xyz(px, py, xyz);
      im.y[py][px] = xyz[1];
      im.sigma[py][px] = film.y_standard_error(px, py);
    }
  return im;
}

// A flat mirror of reflectance 1 under a 2 deg sun 45 deg from its normal. A
// camera looking at the mirror from view_deg on the other side of the normal
// sees the reflection (view_deg - 45) deg away from the sun's centre: inside
// the disk (1 deg half angle) it renders L_v, outside it renders 0. The
// 0.5 deg field of view keeps every camera ray within 0.36 deg of the centre
// ray, so each view lies wholly inside or wholly outside the disk.
TEST(SunDisk, MirrorReflectsTheSunsLuminance) {
  const double e = 100000.0, diameter = 2.0;
  const double exact = disk_luminance(e, diameter);
  const glm::dvec3 travel = -in_plane(45.0);
  for (const double view_deg : {45.0, 45.5, 46.5, 55.0}) {
    const glm::dvec3 eye = 2.0 * in_plane(-view_deg);
    const std::string json = R"({
      "camera": {"position": )" + vec(eye) + R"(, "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 0.5},
      "materials": {"mirror": {"type": "mirror", "reflectance": 1}},
      "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "mirror"}],
      "lights": [{"type": "directional", "direction": )" + vec(travel) + R"(, "spectrum": "D65",
                  "illuminance": 100000, "angular_diameter": 2}]
    })";
    const Image im = render_view(json, 64);
    const bool inside = view_deg - 45.0 < 0.5 * diameter;
    for (int py = 0; py < 3; ++py)
      for (int px = 0; px < 3; ++px) {
        if (inside)
          EXPECT_LT(std::abs(im.y[py][px] - exact), 4 * im.sigma[py][px])
              << view_deg << " pixel " << px << "," << py << ": " << im.y[py][px] << " vs " << exact;
        else
          EXPECT_EQ(im.y[py][px], 0.0) << view_deg << " pixel " << px << "," << py;
      }
    std::printf("[ figures  ] mirror, reflection %.1f deg off the sun: %.6g +- %.3g cd/m2 (exact %.6g)\n",
                view_deg - 45.0, im.y[1][1], im.sigma[1][1], inside ? exact : 0.0);
  }
}

// A sun of angular diameter 0 stays a delta light: the scene does not list it
// at infinity, and the mirror view of its direction renders 0.
TEST(SunDisk, DeltaSunIsNotSeenByEscapedRays) {
  const std::string json = R"({
    "camera": {"position": )" + vec(2.0 * in_plane(-45.0)) + R"(, "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 0.5},
    "materials": {"mirror": {"type": "mirror", "reflectance": 1}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "mirror"}],
    "lights": [{"type": "directional", "direction": )" + vec(-in_plane(45.0)) + R"(, "spectrum": "D65",
                "illuminance": 100000}]
  })";
  EXPECT_TRUE(Scene::build(parse_scene(json, "sun.json"))->infinite_lights().empty());
  const Image im = render_view(json, 4);
  for (int py = 0; py < 3; ++py)
    for (int px = 0; px < 3; ++px) EXPECT_EQ(im.y[py][px], 0.0) << px << "," << py;
}

// A camera looking straight at the disk sees L_v too (a camera ray escaping into it).
TEST(SunDisk, CameraSeesTheDisk) {
  const double exact = disk_luminance(100000.0, 0.53);
  const Image im = render_view(R"({
    "camera": {"position": [0, 1, 0], "look_at": [0.3, 2, 0.2], "up": [0, 0, 1], "fov": 0.05},
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "grey"}],
    "lights": [{"type": "directional", "direction": [-0.3, -1, -0.2], "spectrum": "D65",
                "illuminance": 100000, "angular_diameter": 0.53}]
  })", 64);
  EXPECT_LT(std::abs(im.y[1][1] - exact), 4 * im.sigma[1][1]) << im.y[1][1] << " vs " << exact;
  std::printf("[ figures  ] camera at the 0.53 deg sun: %.6g +- %.3g cd/m2 (exact %.6g)\n", im.y[1][1], im.sigma[1][1],
              exact);
}

// A rough Cook-Torrance plane (GGX, dielectric Fresnel of index 1.5, no
// diffuse base: f is the same at every wavelength) under a 10 deg sun 30 deg
// from its normal, seen from a direction whose mirror reflection lies off_deg
// from the sun's centre. Its luminance is
//
//   Y = L_v int_cone f(wo, wi) cos(theta_i) d omega,   L_v = E_v / (pi sin^2 alpha),
//
// computed here by a midpoint rule in (theta, phi) about the sun's axis
// (800 x 720 nodes; the integrand is smooth, the error far below the noise).
// The path tracer (next-event estimation + BSDF sampling, MIS) and a
// light-sampling-only estimate must both agree with it within 4 sigma.
TEST(SunDisk, GlossySurfaceWithMisMatchesTheIntegral) {
  const double e = 100000.0, diameter = 10.0, alpha = 0.5 * diameter * kDeg;
  const double l_v = disk_luminance(e, diameter);
  const glm::dvec3 to_sun = in_plane(30.0);
  struct Case {
    const char* roughness;
    double off_deg;
    double max_rel_sigma;
  };
  for (const Case& c : {Case{"0.5", 8.0, 5e-3}, Case{"0.15", 3.0, 5e-3}}) {
    const std::string json = std::string(R"({
      "materials": {"gloss": {"type": "cook_torrance", "roughness": )") + c.roughness + R"(, "ior": 1.5}},
      "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "gloss"}],
      "lights": [{"type": "directional", "direction": )" + vec(-to_sun) + R"(, "spectrum": "D65",
                  "illuminance": 100000, "angular_diameter": 10}]
    })";
    const SceneDescription d = parse_scene(json, "gloss.json");
    const auto scene = Scene::build(d);
    ASSERT_EQ(scene->infinite_lights().size(), 1u);  // the disk sun is a light at infinity
    const InfiniteLight& sun = *scene->infinite_lights()[0];
    const Bsdf& bsdf = *scene->binding(0).bsdf;
    const Frame frame = Frame::from_normal({0, 1, 0});

    // The view: wo is the mirror image of a direction off_deg beyond the sun.
    const glm::dvec3 wo_d = in_plane(-(30.0 + c.off_deg));
    const glm::vec3 wo(wo_d), wo_local = frame.to_local(wo);
    const auto lambda0 = SampledWavelengths::sample_visible(0.37);

    // The exact value: the midpoint rule over the cone.
    glm::dvec3 t, b;
    orthonormal_basis(to_sun, t, b);
    const int nt = 800, np = 720;
    double integral = 0.0;
    for (int i = 0; i < nt; ++i) {
      const double theta = (i + 0.5) * alpha / nt;
      double ring = 0.0;
      for (int j = 0; j < np; ++j) {
        const double phi = (j + 0.5) * 2 * kPi / np;
        const glm::dvec3 w = std::cos(theta) * to_sun + std::sin(theta) * (std::cos(phi) * t + std::sin(phi) * b);
        const glm::vec3 wi_local = frame.to_local(glm::vec3(w));
        ring += static_cast<double>(bsdf.eval(wo_local, wi_local, lambda0)[0]) * w.y;
      }
      integral += ring * (2 * kPi / np) * std::sin(theta) * (alpha / nt);
    }
    const double exact = l_v * integral;
    // f does not depend on the wavelength, so Y is L_v times the integral.
    {
      const glm::vec3 wi_local = frame.to_local(glm::vec3(to_sun));
      const SampledSpectrum f = bsdf.eval(wo_local, wi_local, lambda0);
      for (int k = 1; k < SampledSpectrum::kSize; ++k) ASSERT_NEAR(f[k], f[0], 1e-6f * f[0]);
    }

    // Light sampling only: L_v f cos / pdf over sun.sample_li.
    test::MeanEstimator nee;
    {
      test::TestRandom rng(41);
      const LightSampleContext ctx{{0, 0, 0}, {0, 1, 0}};
      for (int k = 0; k < 100000; ++k) {
        const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
        const auto s = sun.sample_li(ctx, u, lambda0);
        ASSERT_TRUE(s);
        const glm::vec3 wi_local = frame.to_local(s->wi);
        nee.add(l_v * static_cast<double>(bsdf.eval(wo_local, wi_local, lambda0)[0] * wi_local.z / s->pdf));
      }
    }

    // The path tracer: a ray from 2 m along wo to the origin, direct lighting (max_depth 1).
    PathTracerSettings settings;
    settings.max_depth = 1;
    const PathTracer tracer(*scene, settings);
    Ray ray;
    ray.origin = 2.0f * wo;
    ray.direction = -wo;
    test::MeanEstimator traced;
    for (std::uint64_t k = 0; k < 100000; ++k) {
      SampleStream stream(9, 0, k);
      SampledWavelengths lambda = SampledWavelengths::sample(WavelengthStrategy::visible, stream.wavelength_u());
      traced.add(estimate_photometric(tracer.radiance(ray, lambda, stream), lambda));
    }

    std::printf("[ figures  ] cook_torrance r %s, highlight %.0f deg off the sun: exact %.6g, MIS %.6g +- %.3g, "
                "light sampling %.6g +- %.3g cd/m2\n",
                c.roughness, c.off_deg, exact, traced.mean(), traced.standard_error(), nee.mean(), nee.standard_error());
    EXPECT_LT(std::abs(traced.mean() - exact), 4 * traced.standard_error()) << c.roughness;
    EXPECT_LT(std::abs(nee.mean() - exact), 4 * nee.standard_error()) << c.roughness;
    EXPECT_LT(traced.standard_error(), c.max_rel_sigma * exact) << c.roughness;
  }
}

}  // namespace
}  // namespace candela
