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

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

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
  s << what << ": estimate " << estimate << ", exact " << exact << ", relative error " << (estimate - exact) / exact
    << ", relative sigma " << sigma / exact << ", tolerance " << tolerance / exact << " relative";
  std::cout << "  " << s.str() << "\n";
  ::testing::Test::RecordProperty(what, s.str());
  return tolerance;
}

void expect_within_4_sigma(const std::string& what, const test::MeanEstimator& m, double exact) {
  const double tolerance = report(what, m.mean(), m.standard_error(), exact);
  EXPECT_NEAR(m.mean(), exact, tolerance) << what;
}

// Draws kPhotons emission samples of light (seed fixed) and checks (1) at the
// fixed wavelengths of SampledWavelengths::sample_uniform(0.37) the mean
// flux_weight against exact_flux (W nm^-1, the light's spectral radiant flux);
// (2) with wavelengths sampled per photon by strategy, the mean of
// flux_weight / pdf(lambda) (averaged over the path's wavelengths) against
// radiant_power(), itself checked against the integral of exact_flux. Also
// that every sample's cos_emission is |cos| between its normal and direction
// (1 with no normal).
void expect_emits_flux(const std::string& name, const Light& light, const Spectrum& exact_flux, std::uint64_t seed,
                       WavelengthStrategy strategy = WavelengthStrategy::uniform) {
  SCOPED_TRACE(name);
  const SampledWavelengths fixed = SampledWavelengths::sample_uniform(0.37);
  std::array<test::MeanEstimator, SampledWavelengths::kSize> spectral;
  test::MeanEstimator power;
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
}

// Area lights: Phi = pi A L per emitting side.
class AreaLightEmission : public ::testing::Test {
 protected:
  void check(const std::string& name, std::uint32_t id, double exact_area, bool two_sided, std::uint64_t seed) {
    geometry.commit();
    EXPECT_NEAR(geometry.shape_area(id), exact_area, 1e-6 * exact_area);
    const Spectrum radiance = warm(100.0);
    const AreaLight light(&geometry, id, radiance, two_sided);
    expect_emits_flux(name, light, radiance * (kPi * exact_area * (two_sided ? 2.0 : 1.0)), seed,
                      WavelengthStrategy::visible);
  }
  GeometryScene geometry;
};

TEST_F(AreaLightEmission, Rectangle) {
  // A tilted 2 x 1.5 rectangle.
  const std::uint32_t id = geometry.add_rectangle({{0.5f, 1.0f, -0.2f}, {2.0f, 0.0f, 0.0f}, {0.0f, 1.2f, 0.9f}});
  check("rectangle", id, 3.0, false, 1);
}

TEST_F(AreaLightEmission, RectangleTwoSided) {
  const std::uint32_t id = geometry.add_rectangle({{0.0f, 2.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.5f, 0.0f, 0.0f}});
  check("two-sided rectangle", id, 0.5, true, 2);
}

TEST_F(AreaLightEmission, Disk) {
  const std::uint32_t id = geometry.add_disk({{1.0f, 2.0f, 3.0f}, {0.0f, -2.0f, 1.0f}, 0.4f});
  check("disk", id, kPi * 0.4 * 0.4, false, 3);
}

TEST_F(AreaLightEmission, DiskTwoSided) {
  const std::uint32_t id = geometry.add_disk({{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 1.5f});
  check("two-sided disk", id, kPi * 1.5 * 1.5, true, 4);
}

TEST_F(AreaLightEmission, Sphere) {
  const std::uint32_t id = geometry.add_sphere({{0.0f, 1.0f, 0.0f}, 0.25f});
  check("sphere", id, 4.0 * kPi * 0.25 * 0.25, false, 5);
}

TEST_F(AreaLightEmission, TriangleMesh) {
  // Two triangles of areas 0.5 and 3 (the small one gets 1 photon in 7).
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {0, 3, 1}};
  mesh.indices = {0, 1, 2, 3, 5, 4};  // the second one faces -z
  const std::uint32_t id = geometry.add_mesh(mesh);
  check("triangle mesh", id, 3.5, false, 6);
}

TEST_F(AreaLightEmission, TriangleMeshTwoSided) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 1}, {0, 3, 1}};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  const std::uint32_t id = geometry.add_mesh(mesh);
  check("two-sided triangle mesh", id, 3.5, true, 7);
}

// Point light: Phi = 4 pi I.
TEST(LightEmission, PointLight) {
  const Spectrum intensity = warm(500.0);
  const PointLight light({1, 2, 3}, intensity);
  expect_emits_flux("point", light, intensity * (4.0 * kPi), 11);
}

// Spot light: Phi = I 2 pi [(1 - cos falloff_start) + (cos falloff_start - cos cone) / 3].
TEST(LightEmission, SpotLight) {
  const Spectrum intensity = warm(800.0);
  const double cone = 40.0 * kDeg, start = 25.0 * kDeg;
  const SpotLight light({0, 3, 0}, {0.3f, -1.0f, 0.1f}, cone, start, intensity);
  const double beam = 2.0 * kPi * ((1.0 - std::cos(start)) + (std::cos(start) - std::cos(cone)) / 3.0);
  expect_emits_flux("spot with falloff", light, intensity * beam, 12);
  // A hard-edged beam wider than a hemisphere: 2 pi (1 - cos 120 deg) = 3 pi.
  const SpotLight wide({0, 0, 0}, {0, 0, 1}, 120.0 * kDeg, 120.0 * kDeg, intensity);
  expect_emits_flux("wide hard-edged spot", wide, intensity * (3.0 * kPi), 13);
}

// Goniometric light from an IES file with quadrant symmetry, turned 30 deg
// about z: Phi = s(lambda) int I d omega, the integral taken here by 5-point
// Gauss-Legendre quadrature on every cell of the table (exact in C, where the
// interpolant is linear; to ~1e-12 in gamma), through intensity(w) in world
// directions -- independent of the table's closed-form cell fluxes.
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
  double flux = 0.0;  // lm
  for (std::size_t i = 0; i + 1 < cs.size(); ++i)
    for (std::size_t j = 0; j + 1 < gs.size(); ++j) {
      const double c0 = cs[i], hc = 0.5 * (cs[i + 1] - cs[i]), g0 = gs[j], hg = 0.5 * (gs[j + 1] - gs[j]);
      for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) {
          const double cd = c0 + hc * (1.0 + x[a]), gd = g0 + hg * (1.0 + x[b]);
          const glm::vec3 dir(r * c_gamma_direction(cd, gd));
          flux += w[a] * w[b] * hc * kDeg * hg * kDeg * std::sin(gd * kDeg) * light.intensity(dir);
        }
    }
  std::cout << "goniometric: quadrature flux " << flux << " lm, table " << light.luminous_flux().value << " lm\n";
  EXPECT_NEAR(light.luminous_flux().value, flux, 1e-6 * flux);
  expect_emits_flux("goniometric (IES)", light, light.spectral_shape() * flux, 14);
}

// Directional light: the flux through the bounding disk, Phi = pi r^2 E.
TEST(LightEmission, DirectionalLight) {
  const Spectrum irradiance = warm(1000.0);
  const glm::vec3 centre(1, 1, 1);
  const float r = 2.0f;
  const DirectionalLight delta({0.2f, -1.0f, 0.4f}, irradiance, 0.0, centre, r);
  ASSERT_TRUE(delta.is_delta());
  expect_emits_flux("directional, delta", delta, irradiance * (kPi * r * r), 21);
  // A 30 deg disk: without cos_emission the estimate would be 2 / (1 + cos 15 deg) = 1.7 % high.
  const DirectionalLight disk({0.2f, -1.0f, 0.4f}, irradiance, 30.0 * kDeg, centre, r);
  ASSERT_FALSE(disk.is_delta());
  expect_emits_flux("directional, 30 deg disk", disk, irradiance * (kPi * r * r), 22);
  // The sun's 0.53 deg.
  const DirectionalLight sun({0.0f, -1.0f, 0.0f}, irradiance, 0.53 * kDeg, centre, r);
  expect_emits_flux("directional, 0.53 deg sun", sun, irradiance * (kPi * r * r), 23);
}

// Uniform environment: radiance L from 4 pi sr through the cross-section pi r^2: Phi = 4 pi^2 r^2 L.
TEST(LightEmission, UniformEnvironment) {
  const Spectrum radiance = warm(50.0);
  const float r = 3.0f;
  const UniformEnvironment env(radiance, {0, -1, 2}, r);
  expect_emits_flux("uniform environment", env, radiance * (4.0 * kPi * kPi * r * r), 31);
}

// CIE overcast sky: Phi = pi r^2 int L d omega = pi r^2 (4 pi / 3) L_z s(lambda).
TEST(LightEmission, CieOvercastSky) {
  const float r = 5.0f;
  const CieOvercastSky sky(Luminance{3000.0}, CieOvercastSky::default_shape(), {0, 0, 0}, r, {0.0f, 0.3f, 1.0f});
  expect_emits_flux("CIE overcast sky", sky, sky.spectral_shape() * (kPi * r * r * 4.0 * kPi / 3.0 * 3000.0), 41);
}

}  // namespace
}  // namespace candela
