#include "lights/goniometric_light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "lights/ies_file.h"
#include "materials/hemisphere_sampling.h"
#include "photometry/photometry.h"
#include "spectral/blackbody.h"
#include "spectral/spectral_integration.h"
#include "support/test_random.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;
const glm::mat3 kIdentity(1.0f);

std::vector<double> range(double lo, double hi, double step) {
  std::vector<double> v;
  const int n = static_cast<int>(std::lround((hi - lo) / step));
  for (int i = 0; i <= n; ++i) v.push_back(lo + step * i);
  return v;
}

// A rotationally symmetric downlight: 1000 cd at nadir, 1000 cos(gamma) to 90, dark above.
CandelaTable downlight() {
  const std::vector<double> g = range(0, 180, 5);
  std::vector<double> cd;
  for (double a : g) cd.push_back(a <= 90 ? 1000.0 * std::cos(a * kPi / 180.0) : 0.0);
  return CandelaTable::from_planes(CPlaneSymmetry::rotational, {0.0}, g, cd);
}

// Different in every C-plane (no symmetry): I = 100 + C (degrees) + gamma / 10.
CandelaTable asymmetric() {
  const std::vector<double> c = range(0, 330, 30), g = range(0, 180, 10);
  std::vector<double> cd;
  for (double a : c)
    for (double b : g) cd.push_back(100.0 + a + b / 10.0);
  return CandelaTable::from_planes(CPlaneSymmetry::none, c, g, cd);
}

glm::vec2 u2(test::TestRandom& rng) {
  return {static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform())};
}

TEST(GoniometricLight, DefaultOrientationOfTheAngles) {
  const auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(c_gamma_direction(0, 0), {0, -1, 0}));     // nadir down
  EXPECT_TRUE(near(c_gamma_direction(123, 180), {0, 1, 0}));  // zenith up
  EXPECT_TRUE(near(c_gamma_direction(0, 90), {1, 0, 0}));     // C0 +x
  EXPECT_TRUE(near(c_gamma_direction(90, 90), {0, 0, -1}));   // C90 -z
  EXPECT_TRUE(near(c_gamma_direction(180, 90), {-1, 0, 0}));
  EXPECT_TRUE(near(c_gamma_direction(270, 90), {0, 0, 1}));
  // Right-handed: C0 x C90 = up (the luminaire's Z).
  EXPECT_TRUE(near(glm::cross(c_gamma_direction(0, 90), c_gamma_direction(90, 90)), {0, 1, 0}));
  for (const auto& [c, g] : std::vector<std::pair<double, double>>{{10, 20}, {200, 100}, {359, 170}, {90, 45}}) {
    const CGamma a = direction_c_gamma(c_gamma_direction(c, g));
    EXPECT_NEAR(a.c_deg, c, 1e-9);
    EXPECT_NEAR(a.gamma_deg, g, 1e-9);
  }
}

TEST(GoniometricLight, IlluminanceUnderTheLight) {
  // I(gamma = 0) = 1000 cd at 2 m: E = I / d^2 = 250 lx.
  const GoniometricLight light({0, 2, 0}, kIdentity, downlight(), blackbody_spectrum(3000.0));
  const auto lambda = SampledWavelengths::sample_visible(0.37);
  const SampledSpectrum s_lambda = light.spectral_shape().sample(lambda);
  const LightSampleContext below{{0, 0, 0}, {0, 1, 0}};
  const auto s = light.sample_li(below, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->delta);
  EXPECT_FLOAT_EQ(s->distance, 2.0f);
  const float cos_theta = glm::dot(s->wi, below.n);
  for (int k = 0; k < SampledSpectrum::kSize; ++k)
    EXPECT_NEAR(s->radiance[k] * cos_theta / s_lambda[k], 250.0f, 250.0f * 1e-5f);
  // The photometric estimate from the spectral samples agrees (the shape is 1 cd per unit).
  EXPECT_NEAR(light.luminous_flux().value, downlight().luminous_flux(), 1e-9);
  // Off axis: the point (2, 0, 0) sees gamma = 45 degrees at d^2 = 8, incidence 45 degrees.
  const LightSampleContext off{{2, 0, 0}, {0, 1, 0}};
  const auto o = light.sample_li(off, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(o.has_value());
  const double expected = 1000.0 * std::cos(kPi / 4) / 8.0 * std::cos(kPi / 4);  // I cos(incidence) / d^2
  EXPECT_NEAR(o->radiance[0] * glm::dot(o->wi, off.n) / s_lambda[0], expected, expected * 1e-3);
  // Above the light: dark, no sample.
  EXPECT_FALSE(light.sample_li({{0, 5, 0}, {0, -1, 0}}, {0.5f, 0.5f}, lambda).has_value());
}

TEST(GoniometricLight, CPlanesFaceTheirDocumentedDirections) {
  const CandelaTable t = asymmetric();
  const GoniometricLight light({0, 0, 0}, kIdentity, t, constant_spectrum(1.0));
  EXPECT_NEAR(light.intensity({1, 0, 0}), 100.0 + 0 + 9, 1e-9);     // C0 on the horizon: +x
  EXPECT_NEAR(light.intensity({0, 0, -1}), 100.0 + 90 + 9, 1e-9);   // C90: -z
  EXPECT_NEAR(light.intensity({-1, 0, 0}), 100.0 + 180 + 9, 1e-9);  // C180: -x
  EXPECT_NEAR(light.intensity({0, 0, 1}), 100.0 + 270 + 9, 1e-9);   // C270: +z
  const glm::vec3 w = glm::normalize(glm::vec3(1, -1, 0));          // C0, gamma 45
  EXPECT_NEAR(light.intensity(w), t.intensity(0, 45), 1e-4);
  // Between C330 and C360 = C0, the table wraps.
  EXPECT_NEAR(t.intensity(345, 90), 0.5 * ((100 + 330 + 9) + (100 + 0 + 9)), 1e-9);
}

TEST(GoniometricLight, RotationAimsTheNadir) {
  // Rz(90 degrees) takes -y to +x: the beam now points along +x, and C0 (+x) to +y.
  const glm::mat3 rz(glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1));  // columns
  const GoniometricLight light({0, 0, 0}, rz, asymmetric(), constant_spectrum(1.0));
  EXPECT_NEAR(light.intensity({1, 0, 0}), asymmetric().intensity(0, 0), 1e-6);
  EXPECT_NEAR(light.intensity({0, 1, 0}), asymmetric().intensity(0, 90), 1e-6);
  EXPECT_NEAR(light.intensity({-1, 0, 0}), asymmetric().intensity(0, 180), 1e-6);
  const glm::mat3 mirror(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
  EXPECT_THROW(GoniometricLight({0, 0, 0}, mirror, asymmetric(), constant_spectrum(1.0)), std::invalid_argument);
  EXPECT_THROW(GoniometricLight({0, 0, 0}, glm::mat3(2.0f), asymmetric(), constant_spectrum(1.0)),
               std::invalid_argument);
}

TEST(GoniometricLight, FluxPowerAndRescale) {
  const Spectrum shape = blackbody_spectrum(2856.0);
  const GoniometricLight light({0, 0, 0}, kIdentity, asymmetric(), shape);
  EXPECT_NEAR(light.luminous_flux().value, asymmetric().luminous_flux(), 1e-9);
  const double shape_w = integrate(scale_to_photometric(shape, 1.0), kLambdaMin, kLambdaMax);
  EXPECT_NEAR(light.radiant_power(), asymmetric().luminous_flux() * shape_w, 1e-9 * light.radiant_power());
  GoniometricOptions o;
  o.flux_lm = 5000.0;
  const GoniometricLight scaled({0, 0, 0}, kIdentity, asymmetric(), shape, o);
  EXPECT_NEAR(scaled.luminous_flux().value, 5000.0, 1e-9);
  EXPECT_NEAR(scaled.intensity({1, 0, 0}) / light.intensity({1, 0, 0}), scaled.rescale(), 1e-9);
  EXPECT_NEAR(scaled.rescale(), 5000.0 / asymmetric().luminous_flux(), 1e-12);
}

TEST(GoniometricLight, EmissionSamplingFollowsTheTable) {
  const GoniometricLight light({1, 2, 3}, kIdentity, downlight(), constant_spectrum(1.0));
  const auto lambda = SampledWavelengths::sample_uniform(0.5);
  const float s0 = light.spectral_shape().sample(lambda)[0];
  test::TestRandom rng(7);
  test::MeanEstimator flux;
  for (int i = 0; i < 100000; ++i) {
    const auto s = light.sample_le(u2(rng), u2(rng), lambda);
    ASSERT_TRUE(s.has_value());
    EXPECT_LE(s->direction.y, 1e-6f);  // a downlight emits nothing upward
    if (i < 200) {
      EXPECT_NEAR(s->pdf_direction, light.pdf_le_direction(s->direction), 1e-3f * s->pdf_direction);
      EXPECT_NEAR(s->radiance[0] / s0, light.intensity(s->direction), 1e-3 * light.intensity(s->direction) + 1e-6);
    }
    flux.add(static_cast<double>(s->radiance[0] / s0 / s->pdf_direction));
  }
  // E[I / pdf] = the flux (pi I0 less the interpolation deficit), within 4 sigma. Nearly
  // proportional sampling makes sigma small: 2.2e-4 relative here, against 4e-3 for
  // uniform-sphere sampling (per-sample relative sigma sqrt(8/3 - 1) for a cosine lobe).
  EXPECT_NEAR(flux.mean(), light.luminous_flux().value, 4.0 * flux.standard_error() + 1e-6 * flux.mean());
  EXPECT_LT(flux.standard_error() / flux.mean(), 5e-4);
  // The pdf integrates to 1 over the sphere (uniform-sphere Monte Carlo).
  test::MeanEstimator integral;
  for (int i = 0; i < 100000; ++i)
    integral.add(static_cast<double>(light.pdf_le_direction(sample_uniform_sphere(u2(rng))) / uniform_sphere_pdf()));
  EXPECT_NEAR(integral.mean(), 1.0, 4.0 * integral.standard_error());
}

TEST(GoniometricLight, FromFilesDescribesLampLumensAndLuminaireFlux) {
  const std::string text =
      "IESNA:LM-63-2002\n[TEST] t\nTILT=NONE\n1 2000 1 3 1 1 2 0 0 0\n1 1 20\n0 45 90\n0\n500 400 0\n";
  const IesFile file = parse_ies(text, "downlight.ies");
  const GoniometricLight light = GoniometricLight::from_ies(file, {0, 3, 0}, kIdentity, constant_spectrum(1.0));
  const std::string d = light.describe();
  EXPECT_NE(d.find("downlight.ies"), std::string::npos) << d;
  EXPECT_NE(d.find("lamp lumens 2000 lm"), std::string::npos) << d;
  EXPECT_NE(d.find("luminaire flux"), std::string::npos) << d;
  EXPECT_NEAR(light.luminous_flux().value, file.luminaire_flux(), 1e-9);
  EXPECT_LT(light.luminous_flux().value, 2000.0);  // a luminaire emits less than its lamps
  const GoniometricLight scaled = GoniometricLight::from_ies(file, {0, 3, 0}, kIdentity, constant_spectrum(1.0), 1200.0);
  EXPECT_NE(scaled.describe().find("requested 1200 lm"), std::string::npos) << scaled.describe();
}

}  // namespace
}  // namespace candela
