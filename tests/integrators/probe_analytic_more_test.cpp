#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>

#include "integrators/probe_test_support.h"
#include "scenes/scene_loader.h"

// More analytic probe cases, each through both integrators (the suite ProbeAnalytic of probe_test_support.h,
// instantiated in probe_test.cpp): the path tracer with its samples, seed 3 and tolerances as always; the photon
// integrator with its own pass count (ProbeRunSettings::samples counts its passes) and 4 of its own standard errors
// (the spread over passes).
//
// Every scene but the integrating sphere gets no photon map (test::expect_no_photon_maps: nothing specular, and no
// surface that could reflect light diffusely twice: none, or a single flat plane): the photon integrator's estimate is
// then next-event estimation to every light at an illuminance probe, and at a luminance probe the cone traced like a
// camera path with next-event estimation at the first diffuse point; both unbiased, so no bias is added. Such a pass
// costs probe_samples next-event estimates per point: 1024 passes take a few hundredths of a second, and as the noise
// per pass is mostly that of its one set of wavelengths (like one path-tracer sample's), the path tracer's precision
// requirements are met unchanged. The sphere is the one case through the global map (see there).

namespace candela {
namespace {

using test::ProbeAnalytic;

constexpr double kPi = std::numbers::pi;

// Runs the probes of a scene (samples: the path tracer's per point, or the photon integrator's passes).
test::IntegratorProbeRun measure(const std::string& json, IntegratorKind kind, std::uint64_t samples,
                                 const std::string& file = "probes.json", const PhotonMapSettings& photon = {},
                                 const std::optional<SppmSettings>& sppm = std::nullopt) {
  return test::measure_scene_probes(json, kind, samples, 3, file, photon, sppm);
}

// Prints the probe with the exact value (the figures quoted in the issue's note) and checks
// |estimate - exact| < 4 std_error + bias and std_error < max_rel_sigma * exact.
void check(const test::IntegratorProbeRun& m, std::size_t probe, double exact, double bias, double max_rel_sigma,
           const char* what) {
  const auto& st = m.run.probes[probe].points[0].photopic;
  std::printf("%-6s %-28s exact %12.6g  estimate %12.6g  std_error %10.3g  samples %8llu  time %.3f s%s\n",
              to_string(m.plan.kind).c_str(), what, exact, st.mean(), st.standard_error(),
              static_cast<unsigned long long>(st.count()), m.seconds, test::photon_maps(m).c_str());
  EXPECT_LT(std::abs(st.mean() - exact), 4.0 * st.standard_error() + bias) << what << ": " << st.mean() << " vs " << exact;
  EXPECT_LT(st.standard_error(), max_rel_sigma * exact) << what;
}

// 4. Integrating sphere: radius R, reflectance rho, an isotropic source of flux Phi at the centre. On the wall
//    E = Phi / (4 pi R^2) (direct) + rho Phi / (4 pi R^2 (1 - rho)) (indirect) = Phi / (4 pi R^2 (1 - rho)).
//    Unbiased at any depth: Russian roulette, no truncation (max_depth 100000).
TEST_P(ProbeAnalytic, IntegratingSphere) {
  for (double rho : {0.5, 0.9}) {
    char json[1024];
    std::snprintf(json, sizeof json, R"({
      "render": {"max_depth": 100000},
      "materials": {"wall": {"type": "lambert", "reflectance": %g}},
      "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "wall"}],
      "lights": [{"type": "point", "position": [0, 0, 0], "spectrum": "D65", "flux": 1000}],
      "probes": [{"name": "wall", "type": "illuminance", "position": [0, -1, 0], "normal": [0, 1, 0]}]
    })", rho);
    const double exact = 1000.0 / (4 * kPi * (1 - rho));
    // Photon: direct light by next-event estimation, the rest by gathering into the global map. Exactly unbiased
    // here: on a sphere the area within chord distance r of a point is pi r^2 (Archimedes), so any radial kernel of
    // the chord distance (k-nearest or, when fewer than k photons lie within the largest radius, fixed-radius)
    // integrates the uniform photon density exactly, and photon paths end by Russian roulette only (max_depth
    // 100000). The photon count does not bias it, so 2000 photons per pass (a pass of rho 0.9 takes ~20 ms); the
    // noise per pass is mostly the pass's wavelengths (~4 % relative, about one path-tracer sample's), so 32 passes
    // give ~0.8 %: the 1 % requirement is kept.
    PhotonMapSettings maps;
    maps.global_photons = 2'000;
    // SPPM: the probe gathers the photons within its radius itself; Archimedes' result makes any radius unbiased
    // here too, so a first radius of 0.25 m (12 % of the scene's bounding radius) gives each pass ~30 times the
    // photons of the default 2 %, and 64 passes of 4000 photons (128 at rho 0.5, which stores fewer photons per
    // emitted one) meet the 1 % requirement.
    SppmSettings progressive;
    progressive.photons = 4'000;
    progressive.initial_radius_m = 0.25f;
    progressive.max_depth = 100000;
    const auto m = measure(json, kind(), sppm() ? (rho > 0.6 ? 64 : 128) : samples(4096, 32), "probes.json", maps, progressive);
    if (photon()) {
      EXPECT_TRUE(m.plan.global_map) << m.plan.global_reason;
    }
    EXPECT_FALSE(m.plan.caustic_map) << m.plan.caustic_reason;
    check(m, 0, exact, 0.0, 1e-2, rho > 0.6 ? "sphere rho 0.9" : "sphere rho 0.5");
  }
}

// 5. Sun: a directional light of illuminance E_perp on a plane tilted by alpha gives E_perp cos(alpha).
TEST_P(ProbeAnalytic, SunOnATiltedPlane) {
  const auto run = measure(R"({
    "lights": [{"type": "directional", "direction": [0, -1, 0], "spectrum": "D65", "illuminance": 100000}],
    "probes": [{"name": "flat", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "tilt30", "type": "illuminance", "position": [0, 0, 0], "normal": [0.5, 0.8660254, 0]},
               {"name": "tilt60", "type": "illuminance", "position": [0, 0, 0], "normal": [0.8660254, 0.5, 0]}]
  })", kind(), samples(4096, 1024));
  test::expect_no_photon_maps(run);
  check(run, 0, 100000.0, 0.0, 5e-3, "sun flat");
  check(run, 1, 100000.0 * std::cos(kPi / 6), 0.0, 5e-3, "sun tilted 30");
  check(run, 2, 100000.0 * std::cos(kPi / 3), 0.0, 5e-3, "sun tilted 60");
}

// 5a. A sun with an angular diameter is a light at infinity: the probe's hemisphere ray can reach it too, MIS-weighted
//     against the light sample. The irradiance stays E_perp cos(tilt) while the whole disk is above the horizon
//     (int_cone omega d omega = pi sin^2(alpha) axis), for the real sun (0.53 deg) and a wide 20 deg disk.
TEST_P(ProbeAnalytic, DiskSunOnATiltedPlane) {
  for (const char* diameter : {"0.53", "20"}) {
    const auto run = measure(std::string(R"({
      "lights": [{"type": "directional", "direction": [0, -1, 0], "spectrum": "D65", "illuminance": 100000,
                  "angular_diameter": )") + diameter + R"(}],
      "probes": [{"name": "flat", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
                 {"name": "tilt60", "type": "illuminance", "position": [0, 0, 0], "normal": [0.8660254, 0.5, 0]}]
    })", kind(), samples(4096, 1024));
    test::expect_no_photon_maps(run);
    const std::string flat = std::string("disk sun ") + diameter + " flat", tilt = std::string("disk sun ") + diameter + " tilt 60";
    check(run, 0, 100000.0, 0.0, 5e-3, flat.c_str());
    check(run, 1, 100000.0 * std::cos(kPi / 3), 0.0, 5e-3, tilt.c_str());
  }
}

// 6. Goniometric: an IES table I(gamma) = I0 cos(gamma) on a 1-degree grid (0 beyond 90 degrees) gives
//    E = I0 cos(gamma) cos(theta) / d^2; bias budget: linear interpolation of cos on a 1-degree grid,
//    at most I0 (pi/180)^2 / 8 = 3.8e-5 I0 relative. Its luminaire flux is pi I0 (interpolant error h^2/12).
TEST_P(ProbeAnalytic, GoniometricCosineLuminaire) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "candela_cosine_ies";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "cosine.ies");
    f << "IESNA:LM-63-2002\n[TEST] cosine\nTILT=NONE\n1 -1 1 181 1 1 2 0 0 0\n1 1 10\n";
    for (int g = 0; g <= 180; ++g) f << g << (g % 10 == 9 ? "\n" : " ");
    f << "\n0\n";
    for (int g = 0; g <= 180; ++g) f << (g <= 90 ? 1000.0 * std::cos(g * kPi / 180.0) : 0.0) << (g % 10 == 9 ? "\n" : " ");
    f << "\n";
  }
  const auto scene_path = (dir / "scene.json").string();
  const std::string json = R"({
    "lights": [{"type": "goniometric", "file": "cosine.ies", "position": [0, 3, 0], "spectrum": "A"}],
    "probes": [{"name": "below", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]},
               {"name": "offset", "type": "illuminance", "position": [2, 0, 1], "normal": [0, 1, 0]}]
  })";
  const auto run = measure(json, kind(), samples(4096, 1024), scene_path);
  test::expect_no_photon_maps(run);
  check(run, 0, 1000.0 / 9.0, 4e-5 * 1000.0 / 9.0, 5e-3, "cosine luminaire below");
  const double d2 = 9.0 + 4.0 + 1.0, c = 3.0 / std::sqrt(d2);
  check(run, 1, 1000.0 * c * c / d2, 4e-5 * 1000.0 * c * c / d2, 5e-3, "cosine luminaire offset");
  const auto scene = Scene::build(parse_scene(json, scene_path));
  const double flux = scene->lights()[0]->luminous_flux().value;
  std::printf("%-28s exact %12.6g  reported %12.6g\n", "cosine luminaire lumens", kPi * 1000.0, flux);
  EXPECT_NEAR(flux / (kPi * 1000.0), 1.0, 1e-4);
}

// 7. Luminance of a Lambertian plane of reflectance rho under illuminance E: L = rho E / pi.
TEST_P(ProbeAnalytic, LuminanceOfALambertianPlane) {
  const auto run = measure(R"({
    "materials": {"grey": {"type": "lambert", "reflectance": 0.6}},
    "shapes": [{"type": "rectangle", "corner": [-50, 0, 50], "edge1": [100, 0, 0], "edge2": [0, 0, -100], "material": "grey"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "spectrum": "D65", "intensity": 1000}],
    "probes": [{"name": "look", "type": "luminance", "position": [0, 1, 1], "direction": [0, -0.70710678, -0.70710678],
                "aperture": 0.2}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(run);
  // E = I / h^2 at the foot; over the 0.2-degree cone (5 mm on the plane) it varies by < 1e-5.
  // Photon: the plane is the only reflecting surface and flat, so the plan leaves the global map out (a flat plane
  // cannot light itself: the exact value has no interreflection, and a gather from it would escape); the estimate is
  // the cone traced to the plane and next-event estimation there, unbiased, the same 1e-5 budget.
  check(run, 0, 0.6 * (1000.0 / 4.0) / kPi, 1e-5 * 0.6 * 250.0 / kPi, 1e-2, "lambertian plane luminance");
}

// 8. Spectral: point sources of the same luminous intensity with D65, A and a 555 nm line (FWHM 1 nm)
//    give the same lux (the line needs more samples: few wavelength samples fall in it).
TEST_P(ProbeAnalytic, SameLuxWhateverTheSpectrum) {
  const char* spectra[] = {R"("D65")", R"("A")", R"({"line": 555, "fwhm": 1})"};
  const char* names[] = {"spectrum D65", "spectrum A", "spectrum 555 nm line"};
  for (int i = 0; i < 3; ++i) {
    const std::string json = std::string(R"({"lights": [{"type": "point", "position": [0, 2, 0], "spectrum": )") +
                             spectra[i] +
                             R"(, "intensity": 1000}], "probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]})";
    // Bound on the standard error: 1 %, and 2 % for the line, which few wavelength samples fall in.
    // Photon: the pass's wavelengths are the whole of the noise (next-event estimation to a point light has none
    // otherwise), so one sub-sample per pass (probe_samples 1, ~1 us a pass) and as many passes as the path tracer's
    // samples; the precision requirements are kept.
    PhotonMapSettings maps;
    maps.probe_samples = 1;
    check(measure(json, kind(), i == 2 ? samples(262144, 262144) : samples(4096, 1024), "probes.json", maps), 0, 250.0,
          0.0, i == 2 ? 2e-2 : 1e-2, names[i]);
  }
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// 5b. Under the CIE overcast sky, the unobstructed horizontal illuminance equals the value the sky is
//     specified with (E_h = 7 pi L_z / 9 when given by its zenith luminance).
TEST_P(ProbeAnalytic, OvercastSkyHorizontalIlluminance) {
  const auto by_illuminance = measure(R"({
    "lights": [{"type": "overcast_sky", "horizontal_illuminance": 10000}],
    "probes": [{"name": "roof", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(by_illuminance);
  check(by_illuminance, 0, 10000.0, 0.0, 1e-2, "overcast sky E_h");
  const auto by_zenith = measure(R"({
    "lights": [{"type": "overcast_sky", "spectrum": "D65", "zenith_luminance": 1000}],
    "probes": [{"name": "roof", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(by_zenith);
  check(by_zenith, 0, 7.0 * kPi * 1000.0 / 9.0, 0.0, 1e-2, "overcast sky from L_z");
  // Through the path tracer (sky sampling and BSDF rays escaping to the sky, MIS-weighted): a large
  // Lambertian plane of reflectance 0.5 under it has luminance 0.5 E_h / pi (each point of the plane
  // sees the whole sky; the probe 1 m up looks at a 2 cm spot of it).
  const auto plane = measure(R"({
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-100, 0, 100], "edge1": [200, 0, 0], "edge2": [0, 0, -200], "material": "grey"}],
    "lights": [{"type": "overcast_sky", "horizontal_illuminance": 10000}],
    "probes": [{"name": "ground", "type": "luminance", "position": [0, 1, 0], "direction": [0, -1, 0], "aperture": 1}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(plane);
  check(plane, 0, 0.5 * 10000.0 / kPi, 0.0, 1e-2, "ground under overcast sky");
}

}  // namespace
}  // namespace candela

namespace candela {
namespace {

// 5c. Two lights at infinity together, a uniform environment of luminance L and an overcast sky of horizontal
//     illuminance E_sky: their illuminances add, E = pi L + E_sky on a horizontal upward probe (NEE to each light,
//     the hemisphere ray escaping to both, each MIS-weighted against its own light sample), and a large Lambertian
//     ground of reflectance rho has luminance rho E / pi (through the path tracer: one light chosen per next-event
//     estimate by power, escaped BSDF rays summing both with that light's selection probability in the MIS weight).
TEST_P(ProbeAnalytic, EnvironmentAndOvercastSkyTogether) {
  const double environment = kPi * 1000.0, sky = 10000.0;
  const auto roof = measure(R"({
    "lights": [{"type": "environment", "spectrum": "A", "luminance": 1000},
               {"type": "overcast_sky", "horizontal_illuminance": 10000}],
    "probes": [{"name": "roof", "type": "illuminance", "position": [0, 0, 0], "normal": [0, 1, 0]}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(roof);
  check(roof, 0, environment + sky, 0.0, 1e-2, "environment + sky E_h");
  const auto ground = measure(R"({
    "materials": {"grey": {"type": "lambert", "reflectance": 0.5}},
    "shapes": [{"type": "rectangle", "corner": [-100, 0, 100], "edge1": [200, 0, 0], "edge2": [0, 0, -200], "material": "grey"}],
    "lights": [{"type": "environment", "spectrum": "A", "luminance": 1000},
               {"type": "overcast_sky", "horizontal_illuminance": 10000}],
    "probes": [{"name": "ground", "type": "luminance", "position": [0, 1, 0], "direction": [0, -1, 0], "aperture": 1}]
  })", kind(), samples(16384, 1024));
  test::expect_no_photon_maps(ground);
  check(ground, 0, 0.5 * (environment + sky) / kPi, 0.0, 1e-2, "ground under env + sky");
}

}  // namespace
}  // namespace candela
