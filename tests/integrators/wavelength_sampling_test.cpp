// The stiff spectral cases of issue 11: narrow emission lines over a floor whose reflectance rises steeply across
// one of them, measured by a luminance probe, against the exact value by deterministic quadrature:
//
//   L = sum over the lamps of  I_v / (pi h^2) * integral(rho V S) / integral(V S),
//
// a point lamp of luminous intensity I_v (cd) and spectral shape S at height h straight above the probe's spot (the
// scene scales S so that K_m integral V I_e = I_v), a Lambertian floor of reflectance rho(lambda). The probe looks
// straight down from 0.1 m within 0.5 degrees: over that 0.9 mm spot E falls by 3e-7 relative, far below the noise.
//
// The scene's adaptive wavelength distribution (spectral/wavelength_distribution.h) is what makes these converge;
// the same scenes with render.wavelengths "visible" give the variance ratios asserted below.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "integrators/probe_test_support.h"
#include "photometry/photometry.h"
#include "scenes/spectrum_parser.h"
#include "spectral/cie_illuminants.h"
#include "spectral/cie_observer.h"
#include "spectral/line_spectrum.h"
#include "spectral/spectral_integration.h"
#include "spectral/tabulated_spectrum.h"

namespace candela {
namespace {

constexpr double kPi = std::numbers::pi;

struct Lamp {
  std::string spectrum_json;  // as in the scene file
  Spectrum shape;             // the same, for the exact value
  double height_m;
  double candela;
};

// The floor: 0.1 up to 580 nm, rising linearly to 0.8 at 590 nm, 0.8 beyond.
Spectrum steep_floor() { return tabulated_spectrum({360, 580, 590, 830}, {0.1, 0.1, 0.8, 0.8}); }

std::string floor_scene(const std::vector<Lamp>& lamps, const std::string& wavelengths) {
  std::string lights;
  for (const Lamp& l : lamps) {
    char one[512];
    std::snprintf(one, sizeof one, R"(%s{"type": "point", "position": [0, %.17g, 0], "spectrum": %s, "intensity": %.17g})",
                  lights.empty() ? "" : ", ", l.height_m, l.spectrum_json.c_str(), l.candela);
    lights += one;
  }
  return R"({
    "render": {"max_depth": 4, "wavelengths": ")" + wavelengths + R"("},
    "materials": {"floor": {"type": "lambert", "reflectance": {"nm": [360, 580, 590, 830], "values": [0.1, 0.1, 0.8, 0.8]}}},
    "shapes": [{"type": "rectangle", "corner": [-5, 0, 5], "edge1": [10, 0, 0], "edge2": [0, 0, -10], "material": "floor"}],
    "lights": [)" + lights + R"(],
    "probes": [{"name": "floor", "type": "luminance", "position": [0, 0.1, 0], "direction": [0, -1, 0], "aperture": 0.5}]
  })";
}

double exact_luminance(const std::vector<Lamp>& lamps) {
  const Spectrum rho = steep_floor();
  double l = 0.0;
  for (const Lamp& p : lamps) {
    const double reflected = integrate_product(p.shape * rho, cie_y_bar(), kLambdaMin, kLambdaMax);
    const double seen = integrate_product(p.shape, cie_y_bar(), kLambdaMin, kLambdaMax);
    l += p.candela / (kPi * p.height_m * p.height_m) * reflected / seen;
  }
  return l;
}

struct Measured {
  double mean, se;
  std::uint64_t n;
  double variance() const { return se * se * static_cast<double>(n); }
};

Measured measure(const std::vector<Lamp>& lamps, const std::string& wavelengths, std::uint64_t samples,
                 std::uint64_t seed = 3, IntegratorKind kind = IntegratorKind::path) {
  const auto m = test::measure_scene_probes(floor_scene(lamps, wavelengths), kind, samples, seed, "floor.json");
  const auto& st = m.run.probes.at(0).points.at(0).photopic;
  return {st.mean(), st.standard_error(), st.count()};
}

const Lamp kSodium{R"({"line": 589.3, "fwhm": 0.5})", line_spectrum(589.3, 0.5), 2.0, 1000.0};
const Lamp kLaser{R"({"line": 532, "fwhm": 0.1})", line_spectrum(532.0, 0.1), 3.0, 400.0};

void expect_converged(const char* what, const std::vector<Lamp>& lamps, IntegratorKind kind = IntegratorKind::path) {
  const double exact = exact_luminance(lamps);
  const Measured a = measure(lamps, "adaptive", 4096, 3, kind);
  std::printf("%-24s %-6s exact %.6g cd/m2  adaptive %.6g +- %.3g (%.3f %%) at %llu samples\n", what,
              to_string(kind).c_str(), exact, a.mean, a.se, 100.0 * a.se / exact, static_cast<unsigned long long>(a.n));
  EXPECT_EQ(a.n, 4096u);
  EXPECT_GT(a.se, 0.0);
  EXPECT_LT(a.se, 0.01 * exact) << what;
  EXPECT_LT(std::abs(a.mean - exact), 4.0 * a.se) << what << ": " << a.mean << " vs " << exact;
}

TEST(WavelengthSampling, SodiumOverASteepFloorConverges) { expect_converged("sodium", {kSodium}); }

// Measured (seed 3): 0.90 % at 4096 samples. Most of that is not the wavelengths' noise but next-event
// estimation's choice of one lamp by radiant power (the laser's 26 %, which add nothing at the sodium
// wavelengths): each lamp alone converges to 0.195 % (sodium) and 0.195 % (laser) at 4096 samples.
TEST(WavelengthSampling, SodiumAndALaserInOneSceneConverge) { expect_converged("sodium + 532 nm laser", {kSodium, kLaser}); }

// The photon integrator's passes share one set of wavelengths, drawn from the same distribution (pass_wavelengths).
TEST(WavelengthSampling, PhotonPassesConvergeToo) {
  expect_converged("sodium + 532 nm laser", {kSodium, kLaser}, IntegratorKind::photon);
}

// The variance per sample with the fixed lobe over that with the adaptive distribution, same seed and count.
//
// Sodium, measured (seed 3, 16384 samples): 6162 (7.62 % vs 0.097 % relative standard error). With the lobe only
// ~90 of the 16384 samples have a wavelength in the line, so the lobe's variance estimate is itself uncertain by
// ~1 / sqrt(90) = 11 %; 4 of those below the figure is 3450: asserted > 3000.
//
// D65: the adaptive distribution keeps the lobe for a broadband lamp (WavelengthDistribution::adapted compares the
// two on the lamp's own luminance: relative variance per sample 0.0012 with the lobe, 0.0091 with the mixture), so
// the ratio is 1: no loss. (The mixture itself, forced on this floor, measured 0.123: the floor's steep red step
// happens to favour it, but a plain D65 image pixel loses 1.56x in variance, which is why the lobe is kept.)
TEST(WavelengthSampling, VarianceRatioSodiumIsLarge) {
  const Measured v = measure({kSodium}, "visible", 16384), a = measure({kSodium}, "adaptive", 16384);
  const double ratio = v.variance() / a.variance();
  std::printf("sodium: variance visible / adaptive = %.4g (se %.3g %% vs %.3g %%)\n", ratio, 100.0 * v.se / v.mean,
              100.0 * a.se / a.mean);
  EXPECT_GT(ratio, 3000.0);
}

// Broadband light: no real loss. D65 point lamp over the same floor.
TEST(WavelengthSampling, VarianceRatioD65IsNoLoss) {
  const Lamp d65{R"("D65")", *cie_illuminant("D65"), 2.0, 1000.0};
  const std::uint64_t n = 65536;
  const Measured v = measure({d65}, "visible", n), a = measure({d65}, "adaptive", n);
  const double exact = exact_luminance({d65});
  const double ratio = a.variance() / v.variance();
  std::printf("D65: variance adaptive / visible = %.4f; adaptive %.6g +- %.3g, visible %.6g +- %.3g, exact %.6g\n",
              ratio, a.mean, a.se, v.mean, v.se, exact);
  EXPECT_LT(std::abs(a.mean - exact), 4.0 * a.se);
  EXPECT_LT(std::abs(v.mean - exact), 4.0 * v.se);
  EXPECT_LT(ratio, 1.05);
  const auto m = test::measure_scene_probes(floor_scene({d65}, "adaptive"), IntegratorKind::path, 2, 3, "floor.json");
  EXPECT_EQ(m.scene->wavelengths().strategy(), WavelengthStrategy::visible);
}

}  // namespace
}  // namespace candela
