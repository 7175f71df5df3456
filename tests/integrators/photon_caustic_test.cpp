// The caustic photon map through a dispersive prism: a narrow beam of a
// spectral line (450, 550 or 650 nm) passes the BK7 prism of scenes/prism.json
// and lands on a black screen; the power-weighted centroid of the caustic
// photons on the screen is compared with where an independent trace (Snell's
// law at both faces of the prism's cross-section, Sellmeier BK7, Fresnel
// weights; integrators/snell_trace_2d.h) puts the beam. Tolerances: 4 standard
// errors of the centroid plus the float32 allowance derived below.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "integrators/photon_tracer.h"
#include "integrators/snell_trace_2d.h"
#include "materials/index_of_refraction.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

using test::PrismCosines;
using test::Ray2;
using test::through_prism;
using test::Vec2;

constexpr double kPi = std::numbers::pi;

// The prism of scenes/prism.json: a 60-degree BK7 prism, its cross-section in (x, z), extruded from y = 0 to 0.12.
const Vec2 kPrism[3] = {{-0.010621, 0.05675}, {-0.043836, -0.037573}, {0.054457, -0.019176}};
constexpr double kBeamX = 0.012;         // where the 550 nm line meets the screen
constexpr double kBeamY = 0.075;        // the beam's height (mid-prism)
constexpr double kScreenZ = 0.5;        // the screen: the plane z = 0.5, facing the prism; x is the dispersion axis
constexpr double kLightDistance = 0.3;  // from the light to the prism's exit point of the reversed ray
constexpr double kConeDeg = 0.1;        // the spot's half angle (hard edge)

// The beam: a camera ray of the shipped spectroscope (x = 0.012 going -z) reversed. Traced at 550 nm from the
// camera side, it leaves the prism towards the slit; a light placed 0.3 m back along it and aimed at the prism
// sends its 550 nm light out along +z at x = 0.012 (reversibility), the other lines deviated either side. (Not the
// central ray x = 0.021918: there the light that reflects three times inside the prism, T R R R T, leaves it
// almost achromatically along +z and lands on the 550 nm band; from x = 0.012 it lands 20 mm away.)
struct Beam {
  Vec2 position, direction;
};
Beam make_beam() {
  const double n550 = named_glass("BK7").value()(550.0);
  const auto out = through_prism(kPrism, {{kBeamX, 0.6}, {0.0, -1.0}}, n550);
  EXPECT_TRUE(out.has_value());
  return {out->o + kLightDistance * out->d, -1.0 * out->d};
}

// Unpolarised Fresnel reflectance for incidence cosine c from index n1 into n2 (1 on total internal reflection).
double fresnel(double c, double n1, double n2) {
  const double s2 = (n1 / n2) * (n1 / n2) * (1.0 - c * c);
  if (s2 >= 1.0) return 1.0;
  const double ct = std::sqrt(1.0 - s2);
  const double rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct), rp = (n1 * ct - n2 * c) / (n1 * ct + n2 * c);
  return 0.5 * (rs * rs + rp * rp);
}

// Where the beam lands on the screen (x) at index n.
struct Predicted {
  double centre = 0.0;    // the beam's central ray
  double centroid = 0.0;  // the Fresnel-weighted centroid of the whole cone (what the photons' mean estimates)
  double min = 1e30, max = -1e30;  // the band's extent (the cone's edge rays)
};

// The central ray, and the centroid over the cone by quadrature. A ray of the cone with height component d_y (its
// elevation out of the cross-section's plane) projects onto (x, z) as a ray obeying Snell's law with the index
// sqrt(n^2 - d_y^2) / sqrt(1 - d_y^2) (the faces are vertical: the y component of n d is conserved; Bravais), and it
// meets the screen where its projection does, so the 2-D trace is exact for every ray of the cone. Its weight is
// the spot's uniform density in solid angle times the two faces' unpolarised transmittances at the 3-D cosines.
Predicted predict(const Beam& beam, double n) {
  const auto land = [&](Vec2 d2, double dy, double* weight) -> std::optional<double> {
    const double h = std::sqrt(1.0 - dy * dy);  // the horizontal part of the unit direction, outside
    const double n_eff = std::sqrt(n * n - dy * dy) / h;
    PrismCosines c;
    const auto out = through_prism(kPrism, {beam.position, d2}, n_eff, &c);
    if (!out || !(out->d.z > 0.0)) return std::nullopt;
    if (weight) {
      const double h_in = std::sqrt(1.0 - dy * dy / (n * n));  // inside the glass
      *weight = (1.0 - fresnel(c.entry * h, 1.0, n)) * (1.0 - fresnel(c.exit * h_in, n, 1.0));
    }
    return out->o.x + (kScreenZ - out->o.z) / out->d.z * out->d.x;
  };
  Predicted p;
  p.centre = land(beam.direction, 0.0, nullptr).value();
  // Midpoint quadrature over the cone, uniform in (cos theta, phi).
  const double cos_cone = std::cos(kConeDeg * kPi / 180.0);
  const Vec2 side{-beam.direction.z, beam.direction.x};  // in-plane, perpendicular to the axis
  constexpr int kRings = 64, kSectors = 128;
  double sw = 0.0, swx = 0.0;
  for (int i = 0; i < kRings; ++i) {
    const double ct = 1.0 - (i + 0.5) / kRings * (1.0 - cos_cone), st = std::sqrt(1.0 - ct * ct);
    for (int j = 0; j < kSectors; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / kSectors;
      // The 3-D direction: ct along the axis, st cos(phi) in-plane sideways, st sin(phi) along y.
      const Vec2 horizontal = ct * beam.direction + (st * std::cos(phi)) * side;
      const double dy = st * std::sin(phi);
      const double h = std::hypot(horizontal.x, horizontal.z);
      double w = 0.0;
      const auto x = land({horizontal.x / h, horizontal.z / h}, dy, &w);
      if (!x) continue;
      sw += w;
      swx += w * *x;
    }
  }
  p.centroid = swx / sw;
  // The band's extent: the cone's edge rays in the plane.
  for (double s : {-1.0, 1.0}) {
    const double st = std::sin(kConeDeg * kPi / 180.0), ct = cos_cone;
    const Vec2 d = ct * beam.direction + (s * st) * side;
    const double x = land(d, 0.0, nullptr).value();
    p.min = std::min(p.min, x), p.max = std::max(p.max, x);
  }
  return p;
}

std::string scene_json(const Beam& beam, double line_nm) {
  char json[2048];
  std::snprintf(json, sizeof json, R"({
    "render": {"max_depth": 8},
    "materials": {"bk7": {"type": "dielectric", "ior": "BK7"}, "black": {"type": "lambert", "reflectance": 0}},
    "shapes": [
      {"type": "mesh", "material": "bk7",
       "positions": [-0.010621, 0.0, 0.05675, -0.043836, 0.0, -0.037573, 0.054457, 0.0, -0.019176,
                     -0.010621, 0.12, 0.05675, -0.043836, 0.12, -0.037573, 0.054457, 0.12, -0.019176],
       "indices": [0, 1, 2, 3, 5, 4, 0, 4, 1, 0, 3, 4, 1, 5, 2, 1, 4, 5, 2, 3, 0, 2, 5, 3]},
      {"type": "rectangle", "corner": [-0.2, 0, %.17g], "edge1": [0.4, 0, 0], "edge2": [0, 0.15, 0], "material": "black"}],
    "lights": [{"type": "spot", "position": [%.17g, %.17g, %.17g], "direction": [%.17g, 0, %.17g], "cone_angle": %g,
                "spectrum": {"line": %g, "fwhm": 4}, "power": 1}]
  })",
                kScreenZ, beam.position.x, kBeamY, beam.position.z, beam.direction.x, beam.direction.z, kConeDeg,
                line_nm);
  return json;
}

// The stored caustic photons of one map, traced at wavelengths whose hero is hero_nm (the companions 50, 100 and
// 150 nm above it).
struct Traced {
  std::vector<Photon> photons;
  PhotonTraceStats stats;
};
constexpr std::uint64_t kPhotons = 100'000;
Traced trace(double line_nm, double hero_nm, double spacing_nm = 50.0) {
  const Beam beam = make_beam();
  const SceneDescription d = parse_scene(scene_json(beam, line_nm), "caustic.json");
  const auto scene = Scene::build(d);
  const SampledWavelengths lambda = SampledWavelengths::sample_uniform(0.0, hero_nm, hero_nm + 4.0 * spacing_nm);
  EXPECT_FLOAT_EQ(lambda[0], static_cast<float>(hero_nm));
  Traced t;
  t.photons = trace_photons(*scene, PhotonMapKind::caustic, kPhotons, d.render.max_depth, lambda, 3, 0, t.stats);
  return t;
}

// float32 allowance for a centroid: the renderer's geometry (vertices, light position and direction) and its
// refraction are float32, so every ray's direction after the prism is off by a few 1e-7 radians (a few ulps of
// each unit vector and of each face's normal, of relative size 6e-8); over the 0.45 m lever arm to the screen that
// is ~1e-7 m. Ten times that.
constexpr double kFloatAllowance = 1e-6;

struct Band {
  double centroid = 0.0, sigma = 0.0, min = 1e30, max = -1e30;
  std::size_t count = 0, outside = 0;
};

// The power-weighted centroid of the photons on the screen within 0.5 mm of the predicted band (photons that met
// the screen after internal reflections land elsewhere), with its standard error from the weighted variance
// (independent photons: sigma^2 = sum w_i^2 (x_i - mean)^2 / (sum w_i)^2).
Band band(const std::vector<Photon>& photons, const Predicted& predicted) {
  const double around = 0.5 * (predicted.min + predicted.max), half = 0.5 * (predicted.max - predicted.min) + 5e-4;
  Band b;
  double sw = 0.0, swx = 0.0;
  for (const Photon& p : photons) {
    if (std::abs(p.position.z - kScreenZ) > 1e-4 || std::abs(p.position.x - around) > half) {
      ++b.outside;
      continue;
    }
    sw += p.power[0];
    swx += p.power[0] * p.position.x;
    ++b.count;
    b.min = std::min(b.min, static_cast<double>(p.position.x));
    b.max = std::max(b.max, static_cast<double>(p.position.x));
  }
  EXPECT_GT(sw, 0.0);
  b.centroid = swx / sw;
  double var = 0.0;
  for (const Photon& p : photons)
    if (std::abs(p.position.z - kScreenZ) <= 1e-4 && std::abs(p.position.x - around) <= half)
      var += std::pow(p.power[0] * (p.position.x - b.centroid), 2);
  b.sigma = std::sqrt(var) / sw;
  return b;
}

TEST(PhotonCaustic, PrismBandsLieWhereSnellsLawPutsThem) {
  const Beam beam = make_beam();
  const double lines[3] = {450.0, 550.0, 650.0};
  Predicted predicted[3];
  Band measured[3];
  for (int i = 0; i < 3; ++i) {
    const double n = named_glass("BK7").value()(lines[i]);
    predicted[i] = predict(beam, n);
    const Traced t = trace(lines[i], lines[i]);
    measured[i] = band(t.photons, predicted[i]);
    const Predicted& p = predicted[i];
    const Band& m = measured[i];
    std::printf("%g nm (n %.6f): central ray x %.7f m, cone centroid %.7f (finite-width shift %+.2e), photon centroid "
                "%.7f +- %.2e m (%zu photons in the band, %zu elsewhere, %llu emitted); band %.5f..%.5f, "
                "predicted %.5f..%.5f\n",
                lines[i], n, p.centre, p.centroid, p.centroid - p.centre, m.centroid, m.sigma, m.count, m.outside,
                static_cast<unsigned long long>(t.stats.emitted), m.min, m.max, p.min, p.max);
    EXPECT_LT(std::abs(m.centroid - p.centroid), 4.0 * m.sigma + kFloatAllowance) << lines[i] << " nm";
    // The photons stay within the cone's edge rays (to the float allowance).
    EXPECT_GT(m.min, p.min - kFloatAllowance) << lines[i] << " nm";
    EXPECT_LT(m.max, p.max + kFloatAllowance) << lines[i] << " nm";
    // Most of the beam is in the band: the two transmittances (about 0.92 here).
    EXPECT_GT(static_cast<double>(m.count), 0.85 * static_cast<double>(kPhotons)) << lines[i] << " nm";
    // Every caustic photon passed the prism and kept only its hero wavelength.
    std::size_t hero_only = 0;
    for (const Photon& ph : t.photons) hero_only += ph.hero_only() ? 1 : 0;
    EXPECT_EQ(hero_only, t.photons.size()) << lines[i] << " nm";
  }
  // Shorter wavelengths are deviated more: the bands are ordered along x as predicted, the gaps between the
  // centroids are the predicted ones, and the bands do not overlap.
  for (int i = 0; i + 1 < 3; ++i) {
    const double gap_p = predicted[i + 1].centroid - predicted[i].centroid;
    const double gap_m = measured[i + 1].centroid - measured[i].centroid;
    const double sigma = std::hypot(measured[i].sigma, measured[i + 1].sigma);
    std::printf("gap %g -> %g nm: predicted %.4e m, measured %.4e +- %.1e m\n", lines[i], lines[i + 1], gap_p, gap_m,
                sigma);
    EXPECT_GT(gap_p, 0.0);  // longer wavelengths, deviated less, land at larger x on this screen
    EXPECT_LT(std::abs(gap_m - gap_p), 4.0 * sigma + 2.0 * kFloatAllowance);
    EXPECT_LT(measured[i].max, measured[i + 1].min) << "bands " << lines[i] << " and " << lines[i + 1] << " overlap";
  }
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// A photon that passed a dispersive event stands for its hero wavelength only (Photon::hero_only): its power[0]
// carries the factor 4 (kSpectrumSamples) of SampledWavelengths::terminate_secondary and its other samples are 0,
// so that the density estimate, whatever the query's wavelengths, puts the companions' light nowhere. Here the
// pass's wavelengths are 450, 550, 650 and 750 nm and the beam is the 550 nm line: a photon refracted at the
// hero's (450 nm) index must not carry the 550 nm line's power to the 450 nm band.
TEST(PhotonCaustic, DispersedPhotonsCarryOnlyTheHeroWavelength) {
  const Traced hero450 = trace(550.0, 450.0, 100.0);
  const Traced hero550 = trace(550.0, 550.0, 50.0);
  // The 550 nm line's spectral power at its centre: 1 W times a unit-integral Gaussian of FWHM 4 nm, W/nm.
  const double sigma = 4.0 / (2.0 * std::sqrt(2.0 * std::log(2.0)));
  const double peak = 1.0 / (sigma * std::sqrt(2.0 * kPi));
  ASSERT_FALSE(hero550.photons.empty());
  // At 450 nm the line (25 sigma away) emits nothing: the 450 nm band is dark, in every sample (photons of zero
  // power need not be stored at all).
  double stored450 = 0.0;
  for (const Photon& p : hero450.photons) {
    EXPECT_TRUE(p.hero_only());
    for (int i = 0; i < kSpectrumSamples; ++i) stored450 += p.power[i];
  }
  std::printf("hero 450 nm: %zu photons stored, total power %g W/nm\n", hero450.photons.size(), stored450);
  EXPECT_EQ(stored450, 0.0);
  // With the hero on the line, each photon refracted twice (weight 1 per event, no roulette loss) carries
  // 4 times its emitted share P g(550) / N.
  std::printf("hero 550 nm photon power %.6g W/nm, 4 P g(550) / N = %.6g\n", hero550.photons[0].power[0],
              4.0 * peak / kPhotons);
  for (const Photon& p : hero550.photons) {
    ASSERT_TRUE(p.hero_only());
    for (int i = 1; i < kSpectrumSamples; ++i) ASSERT_EQ(p.power[i], 0.0f) << "companion " << i;
    ASSERT_NEAR(p.power[0], 4.0 * peak / kPhotons, 1e-3 * 4.0 * peak / kPhotons);
  }
}

}  // namespace
}  // namespace candela
