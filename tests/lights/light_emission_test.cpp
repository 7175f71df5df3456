// Photon emission in flux units, for every kind of light: the mean of
// LightLeSample::flux_weight() over a light's emission samples is its
// spectral radiant flux Phi(lambda) at each wavelength, and weighted by the
// wavelength pdf it integrates to radiant_power().
//
// Each check is a Monte Carlo estimate compared within 4 standard errors of
// the mean, computed from the samples, plus a floor of 2e-5 of the exact
// value for float rounding. Several of these estimators have (nearly) zero
// variance -- cosine-weighted emission from an area light, a uniform
// environment, the sky sampled by its own distribution -- and there only the
// floor is left, which still rejects any missing factor (a cosine, pi, a side,
// a pdf). The numbers are printed and recorded as test properties.
//
// Where a light's weight is constant (its pdfs proportional to its emission)
// the flux alone cannot tell whether the photons go where the pdfs say: any
// distribution would give the same mean. So each light also checks
// power-weighted moments of its photons' directions and origins (mean cosine
// to the normal, centroid, ...) against their exact values, the same way.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/geometry_scene.h"
#include "lights/area_light.h"
#include "lights/cie_overcast_sky.h"
#include "lights/directional_light.h"
#include "lights/goniometric_light.h"
#include "lights/ies_file.h"
#include "lights/point_light.h"
#include "lights/spot_light.h"
#include "lights/uniform_environment.h"
#include "photometry/photometry.h"
#include "spectral/blackbody.h"
#include "spectral/spectral_integration.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr int kPhotons = 100000;
constexpr double kRoundingFloor = 2e-5;  // relative: float rounding of one sample's weight

glm::vec2 u2(test::TestRandom& rng) {
  return {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())};
}

// A warm, strongly sloped spectrum (so that wavelength sampling has variance) of `units`
// photometric units (cd, cd/m^2 or lx, as the light reads it).
Spectrum warm(double units) { return scale_to_photometric(blackbody_spectrum(2700.0), units); }

// Prints and records estimate, exact value, sigma and the tolerance 4 sigma + floor; returns the tolerance.
double report(const std::string& what, double estimate, double sigma, double exact) {
  const double tolerance = 4.0 * sigma + kRoundingFloor * std::abs(exact);
  std::ostringstream s;
  const double scale = std::abs(exact) > 1e-9 ? std::abs(exact) : 1.0;
  s << what << ": estimate " << estimate << ", exact " << exact << ", relative error " << (estimate - exact) / scale
    << ", relative sigma " << sigma / scale << ", tolerance " << tolerance / scale << " relative";
  std::cout << "  " << s.str() << "\n";
  ::testing::Test::RecordProperty(what, s.str());
  return tolerance;
}

void expect_within_4_sigma(const std::string& what, const test::MeanEstimator& m, double exact) {
  const double tolerance = report(what, m.mean(), m.standard_error(), exact);
  EXPECT_NEAR(m.mean(), exact, tolerance) << what;
}

// A function of one photon and its exact power-weighted mean, int g dPhi / Phi.
struct Moment {
  std::string name;
  std::function<double(const LightLeSample&)> g;
  double mean;
};

// Draws kPhotons emission samples of light (seed fixed) and checks (1) at the
// fixed wavelengths of SampledWavelengths::sample_uniform(0.37) the mean
// flux_weight against exact_flux (W nm^-1, the light's spectral radiant flux);
// (2) with wavelengths sampled per photon by strategy, the mean of
// flux_weight / pdf(lambda) (averaged over the path's wavelengths) against
// radiant_power(), itself checked against the integral of exact_flux. Also
// that every sample's cos_emission is |cos| between its normal and direction
// (1 with no normal); (3) for each moment, the mean of flux_weight g at the
// first fixed wavelength against Phi(lambda) times the moment's exact mean.
void expect_emits_flux(const std::string& name, const Light& light, const Spectrum& exact_flux, std::uint64_t seed,
                       const std::vector<Moment>& moments,
                       WavelengthStrategy strategy = WavelengthStrategy::uniform) {
  SCOPED_TRACE(name);
  const SampledWavelengths fixed = SampledWavelengths::sample_uniform(0.37);
  std::array<test::MeanEstimator, SampledWavelengths::kSize> spectral;
  test::MeanEstimator power;
  std::vector<test::MeanEstimator> weighted(moments.size());
  test::TestRandom rng(seed);
  int missing = 0;
  for (int i = 0; i < kPhotons; ++i) {
    const glm::vec2 up = u2(rng), ud = u2(rng);
    const SampledWavelengths lambda = SampledWavelengths::sample(strategy, rng.uniform());
    const auto s = light.sample_le(up, ud, fixed);
    const auto t = light.sample_le(up, ud, lambda);
    ASSERT_EQ(s.has_value(), t.has_value());
    if (!s) {  // a photon that carries nothing still counts
      ++missing;
      for (auto& m : spectral) m.add(0.0);
      power.add(0.0);
      for (auto& m : weighted) m.add(0.0);
      continue;
    }
    ASSERT_GE(s->cos_emission, 0.0f);
    ASSERT_LE(s->cos_emission, 1.0f);
    if (glm::dot(s->normal, s->normal) > 0.0f)
      ASSERT_NEAR(s->cos_emission, std::abs(glm::dot(s->normal, s->direction)), 2e-6f) << i;
    else
      ASSERT_EQ(s->cos_emission, 1.0f);
    const SampledSpectrum w = s->flux_weight();
    for (int k = 0; k < SampledWavelengths::kSize; ++k) spectral[k].add(w[k]);
    for (std::size_t j = 0; j < moments.size(); ++j) weighted[j].add(w[0] * moments[j].g(*s));
    const SampledSpectrum v = t->flux_weight();
    double x = 0.0;
    for (int k = 0; k < SampledWavelengths::kSize; ++k)
      if (lambda.pdf(k) > 0.0f) x += static_cast<double>(v[k]) / lambda.pdf(k);
    power.add(x / SampledWavelengths::kSize);
  }
  std::cout << name << " (" << kPhotons << " photons, " << missing << " empty)\n";
  for (int k = 0; k < SampledWavelengths::kSize; ++k) {
    std::ostringstream what;
    what << name << " Phi(" << fixed[k] << " nm) W/nm";
    expect_within_4_sigma(what.str(), spectral[k], exact_flux(fixed[k]));
  }
  const double exact_power = integrate(exact_flux, kLambdaMin, kLambdaMax);
  EXPECT_NEAR(light.radiant_power(), exact_power, 1e-6 * exact_power);
  expect_within_4_sigma(name + " radiant power W", power, light.radiant_power());
  for (std::size_t j = 0; j < moments.size(); ++j) {
    const double phi = exact_flux(fixed[0]);
    const test::MeanEstimator& m = weighted[j];
    const std::string what = name + " moment " + moments[j].name;
    // Relative to Phi (the moment's mean may be 0): report and compare mean(w g) / Phi.
    report(what + " (per Phi)", m.mean() / phi, m.standard_error() / phi, moments[j].mean);
    EXPECT_NEAR(m.mean() / phi, moments[j].mean, (4.0 * m.standard_error()) / phi + kRoundingFloor) << what;
  }
}

double x_of(const glm::vec3& v) { return v.x; }
double y_of(const glm::vec3& v) { return v.y; }
double z_of(const glm::vec3& v) { return v.z; }

// Area lights: Phi = pi A L per emitting side.
class AreaLightEmission : public ::testing::Test {
 protected:
  // Every area light: cosine-weighted directions about the emitting side's
  // normal, int cos^2 / int cos = (2 pi / 3) / pi = 2/3; plus the shape's own
  // moments (its centroid, ...).
  void check(const std::string& name, std::uint32_t id, double exact_area, bool two_sided, std::uint64_t seed,
             std::vector<Moment> moments) {
    geometry.commit();
    EXPECT_NEAR(geometry.shape_area(id), exact_area, 1e-6 * exact_area);
    const Spectrum radiance = warm(100.0);
    const AreaLight light(&geometry, id, radiance, two_sided);
    moments.push_back({"cos to the normal", [](const LightLeSample& s) { return glm::dot(s.direction, s.normal); },
                       2.0 / 3.0});
    expect_emits_flux(name, light, radiance * (kPi * exact_area * (two_sided ? 2.0 : 1.0)), seed, moments,
                      WavelengthStrategy::visible);
  }
  // For a flat shape of normal n: the mean of dot(direction, n), 2/3 one-sided and 0 two-sided.
  static Moment along(glm::vec3 n, bool two_sided) {
    return {"cos to the shape's normal", [n](const LightLeSample& s) { return glm::dot(s.direction, n); },
            two_sided ? 0.0 : 2.0 / 3.0};
  }
  static std::vector<Moment> centroid(glm::dvec3 c) {
    return {{"origin x", [](const LightLeSample& s) { return x_of(s.origin); }, c.x},
            {"origin y", [](const LightLeSample& s) { return y_of(s.origin); }, c.y},
            {"origin z", [](const LightLeSample& s) { return z_of(s.origin); }, c.z}};
  }
  static std::vector<Moment> with(std::vector<Moment> a, const Moment& b) {
    a.push_back(b);
    return a;
  }
  GeometryScene geometry;
};

TEST_F(AreaLightEmission, Rectangle) {
  // A tilted 2 x 1.5 rectangle.
  const std::uint32_t id = geometry.add_rectangle({{0.5f, 1.0f, -0.2f}, {2.0f, 0.0f, 0.0f}, {0.0f, 1.2f, 0.9f}});
  const glm::vec3 n = glm::normalize(glm::cross(glm::vec3(2, 0, 0), glm::vec3(0, 1.2f, 0.9f)));
  check("rectangle", id, 3.0, false, 1, with(centroid({1.5, 1.6, 0.25}), along(n, false)));
}

TEST_F(AreaLightEmission, RectangleTwoSided) {
  const std::uint32_t id = geometry.add_rectangle({{0.0f, 2.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.5f, 0.0f, 0.0f}});
  check("two-sided rectangle", id, 0.5, true, 2, with(centroid({0.25, 2.0, 0.5}), along({0, 1, 0}, true)));
}

TEST_F(AreaLightEmission, Disk) {
  const std::uint32_t id = geometry.add_disk({{1.0f, 2.0f, 3.0f}, {0.0f, -2.0f, 1.0f}, 0.4f});
  check("disk", id, kPi * 0.4 * 0.4, false, 3,
        with(centroid({1, 2, 3}), along(glm::normalize(glm::vec3(0, -2, 1)), false)));
}

TEST_F(AreaLightEmission, DiskTwoSided) {
  const std::uint32_t id = geometry.add_disk({{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 1.5f});
  // Uniform by area: the mean squared distance from the centre is r^2 / 2.
  check("two-sided disk", id, kPi * 1.5 * 1.5, true, 4,
        {along({0, 0, 1}, true),
         {"|origin|^2 / r^2", [](const LightLeSample& s) { return glm::dot(s.origin, s.origin) / 2.25; }, 0.5}});
}

TEST_F(AreaLightEmission, Sphere) {
  const std::uint32_t id = geometry.add_sphere({{0.0f, 1.0f, 0.0f}, 0.25f});
  // Uniform over the sphere: outward normals, mean squared coordinate r^2 / 3 about the centre.
  check("sphere", id, 4.0 * kPi * 0.25 * 0.25, false, 5,
        with(centroid({0, 1, 0}),
             {"cos to the outward radius",
              [](const LightLeSample& s) { return glm::dot(s.direction, (s.origin - glm::vec3(0, 1, 0)) / 0.25f); },
              2.0 / 3.0}));
}

TEST_F(AreaLightEmission, TriangleMesh) {
  // Two triangles of areas 0.5 and 3 (the small one gets 1 photon in 7).
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {0, 3, 1}};
  mesh.indices = {0, 1, 2, 3, 5, 4};  // the second one faces -z
  const std::uint32_t id = geometry.add_mesh(mesh);
  // By area: the centroid (0.5 (1/3, 1/3, 0) + 3 (2/3, 1, 1)) / 3.5, and the normals (0.5 (+z) + 3 (-z)) / 3.5.
  check("triangle mesh", id, 3.5, false, 6,
        with(centroid({13.0 / 21.0, 19.0 / 21.0, 6.0 / 7.0}),
             {"normal z", [](const LightLeSample& s) { return z_of(s.normal); }, -5.0 / 7.0}));
}

TEST_F(AreaLightEmission, TriangleMeshTwoSided) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {0, 3, 1}};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  const std::uint32_t id = geometry.add_mesh(mesh);
  check("two-sided triangle mesh", id, 3.5, true, 7,
        with(centroid({13.0 / 21.0, 19.0 / 21.0, 6.0 / 7.0}),
             {"normal z", [](const LightLeSample& s) { return z_of(s.normal); }, 0.0}));
}

// Point light: Phi = 4 pi I; isotropic, so the mean of w_x^2 is 1/3 and of w_y 0.
TEST(LightEmission, PointLight) {
  const Spectrum intensity = warm(500.0);
  const PointLight light({1, 2, 3}, intensity);
  expect_emits_flux("point", light, intensity * (4.0 * kPi), 11,
                    {{"direction x^2", [](const LightLeSample& s) { return x_of(s.direction) * x_of(s.direction); },
                      1.0 / 3.0},
                     {"direction y", [](const LightLeSample& s) { return y_of(s.direction); }, 0.0},
                     {"origin z", [](const LightLeSample& s) { return z_of(s.origin); }, 3.0}});
}

// Spot light: Phi = I 2 pi [(1 - cos falloff_start) + (cos falloff_start - cos cone) / 3]. The mean
// cosine to the axis: int f mu d omega / int f d omega, with the plateau giving pi (1 - cs^2) and the
// squared ramp (width D = cs - cc) 2 pi D (cc / 3 + D / 4).
TEST(LightEmission, SpotLight) {
  const Spectrum intensity = warm(800.0);
  const double cone = 40.0 * kDeg, start = 25.0 * kDeg;
  const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -1.0f, 0.1f));
  const SpotLight light({0, 3, 0}, axis, cone, start, intensity);
  const double cs = std::cos(start), cc = std::cos(cone), d = cs - cc;
  const double beam = 2.0 * kPi * ((1.0 - cs) + d / 3.0);
  const double mean_cos = (kPi * (1.0 - cs * cs) + 2.0 * kPi * d * (cc / 3.0 + d / 4.0)) / beam;
  const auto cos_to = [](glm::vec3 a) {
    return [a](const LightLeSample& s) { return static_cast<double>(glm::dot(s.direction, a)); };
  };
  expect_emits_flux("spot with falloff", light, intensity * beam, 12, {{"cos to the axis", cos_to(axis), mean_cos}});
  // A hard-edged beam wider than a hemisphere: 2 pi (1 - cos 120 deg) = 3 pi; uniform in it, so the
  // mean cosine is (1 + cos 120 deg) / 2 = 1/4 (the weight alone is constant here).
  const SpotLight wide({0, 0, 0}, {0, 0, 1}, 120.0 * kDeg, 120.0 * kDeg, intensity);
  expect_emits_flux("wide hard-edged spot", wide, intensity * (3.0 * kPi), 13,
                    {{"cos to the axis", cos_to({0, 0, 1}), 0.25},
                     {"direction x", [](const LightLeSample& s) { return x_of(s.direction); }, 0.0}});
}

// Goniometric light from an IES file with quadrant symmetry, turned 30 deg
// about z: Phi = s(lambda) int I d omega, the integral taken here by 5-point
// Gauss-Legendre quadrature on every cell of the table (exact in C, where the
// interpolant is linear; to ~1e-12 in gamma), through intensity(w) in world
// directions -- independent of the table's closed-form cell fluxes. The
// same quadrature gives the power-weighted mean direction.
TEST(LightEmission, GoniometricLightFromIes) {
  const std::string text =
      "IESNA:LM-63-2002\n[TEST] emission\nTILT=NONE\n"
      "1 -1 1 7 3 1 2 0 0 0\n1 1 30\n"
      "0 30 60 90 120 150 180\n0 45 90\n"
      "800 700 500 300 150 60 20\n"
      "700 650 450 250 100 40 10\n"
      "600 550 400 200 80 30 5\n";
  const IesFile file = parse_ies(text, "emission.ies");
  const double c = std::cos(30.0 * kDeg), s = std::sin(30.0 * kDeg);
  const glm::mat3 rotation(glm::vec3(c, s, 0), glm::vec3(-s, c, 0), glm::vec3(0, 0, 1));
  const GoniometricLight light = GoniometricLight::from_ies(file, {0, 2, 0}, rotation, blackbody_spectrum(3000.0));

  constexpr std::array<double, 5> x = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                       0.9061798459386640};
  constexpr std::array<double, 5> w = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                       0.2369268850561891, 0.2369268850561891};
  const auto& cs = light.table().c_angles();
  const auto& gs = light.table().gamma_angles();
  const glm::dmat3 r(rotation);
  double flux = 0.0;           // lm
  glm::dvec3 first(0.0);       // int I w d omega, lm
  for (std::size_t i = 0; i + 1 < cs.size(); ++i)
    for (std::size_t j = 0; j + 1 < gs.size(); ++j) {
      const double c0 = cs[i], hc = 0.5 * (cs[i + 1] - cs[i]), g0 = gs[j], hg = 0.5 * (gs[j + 1] - gs[j]);
      for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) {
          const double cd = c0 + hc * (1.0 + x[a]), gd = g0 + hg * (1.0 + x[b]);
          const glm::vec3 dir(r * c_gamma_direction(cd, gd));
          const double f = w[a] * w[b] * hc * kDeg * hg * kDeg * std::sin(gd * kDeg) * light.intensity(dir);
          flux += f;
          first += f * glm::dvec3(dir);
        }
    }
  std::cout << "goniometric: quadrature flux " << flux << " lm, table " << light.luminous_flux().value << " lm\n";
  EXPECT_NEAR(light.luminous_flux().value, flux, 1e-6 * flux);
  // The mean direction of the power: mostly down, and tilted toward C0 -- turned to +x +y by the rotation.
  const glm::dvec3 mean = first / flux;
  expect_emits_flux("goniometric (IES)", light, light.spectral_shape() * flux, 14,
                    {{"direction x", [](const LightLeSample& q) { return x_of(q.direction); }, mean.x},
                     {"direction y", [](const LightLeSample& q) { return y_of(q.direction); }, mean.y},
                     {"direction z", [](const LightLeSample& q) { return z_of(q.direction); }, mean.z}});
}

// The photons' origins on a light at infinity's disk of radius r about
// centre - r direction: uniform by area, so the mean squared offset is r^2 / 2;
// and every one a radius before the centre along its direction.
std::vector<Moment> bounding_disk(glm::vec3 centre, float r) {
  return {{"origin offset^2 / r^2",
           [centre, r](const LightLeSample& s) {
             const glm::vec3 o = s.origin - centre + s.direction * r;
             return glm::dot(o, o) / (r * r);
           },
           0.5},
          {"(origin - centre) . direction / r",
           [centre, r](const LightLeSample& s) { return glm::dot(s.origin - centre, s.direction) / r; }, -1.0}};
}

// Directional light: the flux through the bounding disk, Phi = pi r^2 E. With
// an angular diameter the power-weighted mean cosine to the axis is
// int cos^2 d omega / int cos d omega = (2/3) (1 - cos^3 alpha) / sin^2 alpha.
TEST(LightEmission, DirectionalLight) {
  const Spectrum irradiance = warm(1000.0);
  const glm::vec3 centre(1, 1, 1);
  const float r = 2.0f;
  const glm::vec3 travel = glm::normalize(glm::vec3(0.2f, -1.0f, 0.4f));
  const auto mean_cos = [](double alpha) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    return 2.0 / 3.0 * (1.0 - c * c * c) / (s * s);
  };
  const auto cos_to = [](glm::vec3 a) {
    return [a](const LightLeSample& s) { return static_cast<double>(glm::dot(s.direction, a)); };
  };
  const DirectionalLight delta(travel, irradiance, 0.0, centre, r);
  ASSERT_TRUE(delta.is_delta());
  expect_emits_flux("directional, delta", delta, irradiance * (kPi * r * r), 21, bounding_disk(centre, r));
  // A 30 deg disk: without cos_emission the estimate would be 2 / (1 + cos 15 deg) = 1.7 % high.
  const DirectionalLight disk(travel, irradiance, 30.0 * kDeg, centre, r);
  ASSERT_FALSE(disk.is_delta());
  std::vector<Moment> m = {{"cos to the axis", cos_to(travel), mean_cos(15.0 * kDeg)},
                           {"origin offset^2 / r^2",
                            [&](const LightLeSample& s) {
                              const glm::vec3 o = s.origin - centre + travel * r;  // from the disk's centre
                              return glm::dot(o, o) / (r * r);
                            },
                            0.5}};
  expect_emits_flux("directional, 30 deg disk", disk, irradiance * (kPi * r * r), 22, m);
  // The sun's 0.53 deg.
  const DirectionalLight sun({0.0f, -1.0f, 0.0f}, irradiance, 0.53 * kDeg, centre, r);
  expect_emits_flux("directional, 0.53 deg sun", sun, irradiance * (kPi * r * r), 23,
                    {{"cos to the axis", cos_to({0, -1, 0}), mean_cos(0.265 * kDeg)}});
}

// Uniform environment: radiance L from 4 pi sr through the cross-section pi r^2: Phi = 4 pi^2 r^2 L;
// directions uniform over the sphere.
TEST(LightEmission, UniformEnvironment) {
  const Spectrum radiance = warm(50.0);
  const float r = 3.0f;
  const glm::vec3 centre(0, -1, 2);
  const UniformEnvironment env(radiance, centre, r);
  std::vector<Moment> m = bounding_disk(centre, r);
  m.push_back({"direction y^2", [](const LightLeSample& s) { return y_of(s.direction) * y_of(s.direction); },
               1.0 / 3.0});
  m.push_back({"direction z", [](const LightLeSample& s) { return z_of(s.direction); }, 0.0});
  expect_emits_flux("uniform environment", env, radiance * (4.0 * kPi * kPi * r * r), 31, m);
}

// CIE overcast sky: Phi = pi r^2 int L d omega = pi r^2 (4 pi / 3) L_z s(lambda). With mu the cosine
// of the direction toward the sky to the zenith, the power-weighted means are
// int (1 + 2 mu) mu d mu / int (1 + 2 mu) d mu = (7/6) / 2 = 7/12 and likewise 5/12 for mu^2.
TEST(LightEmission, CieOvercastSky) {
  const float r = 5.0f;
  const glm::vec3 centre(0, 0, 0), up = glm::normalize(glm::vec3(0.0f, 0.3f, 1.0f));
  const CieOvercastSky sky(Luminance{3000.0}, CieOvercastSky::default_shape(), centre, r, {0.0f, 0.3f, 1.0f});
  const auto mu = [up](const LightLeSample& s) { return -static_cast<double>(glm::dot(s.direction, up)); };
  std::vector<Moment> m = bounding_disk(centre, r);
  m.push_back({"mu", mu, 7.0 / 12.0});
  m.push_back({"mu^2", [mu](const LightLeSample& s) { return mu(s) * mu(s); }, 5.0 / 12.0});
  m.push_back({"direction x", [](const LightLeSample& s) { return x_of(s.direction); }, 0.0});
  expect_emits_flux("CIE overcast sky", sky, sky.spectral_shape() * (kPi * r * r * 4.0 * kPi / 3.0 * 3000.0), 41, m);
}

}  // namespace
}  // namespace candela
