#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "photometry/photometry.h"
#include "scenes/scene.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

// An IES file in a scene: an isotropic 1000 cd table (gamma 0-180, one C
// plane), placed 2 m above the origin, gives 250 lx at the origin and 4 pi
// 1000 lm; "flux" rescales it.
TEST(GoniometricScene, IesFileLoadsWithItsPlacementAndFlux) {
  const fs::path dir = fs::path(testing::TempDir()) / "candela_gonio";
  fs::create_directories(dir);
  std::ofstream(dir / "iso.ies") << "IESNA:LM-63-2002\n[TEST] iso\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 10\n"
                                    "0 90 180\n0\n1000 1000 1000\n";
  const std::string scene = R"({"lights": [{"type": "goniometric", "file": "iso.ies", "position": [0, 2, 0], "spectrum": "A"}]})";
  const auto d = parse_scene(scene, (dir / "scene.json").string());
  const auto s = Scene::build(d);
  ASSERT_EQ(s->lights().size(), 1u);
  EXPECT_NEAR(s->lights()[0]->luminous_flux().value, 4.0 * std::numbers::pi * 1000.0, 1e-6 * 4e3 * std::numbers::pi);
  // Photometric value of the radiance arriving at the origin (delta light: I / d^2) is 250 lx at normal incidence.
  const auto lambda = SampledWavelengths::sample_visible(0.37);
  const auto li = s->lights()[0]->sample_li({{0, 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, lambda);
  ASSERT_TRUE(li.has_value());
  EXPECT_NEAR(li->wi.y, 1.0f, 1e-6f);
  // The Monte Carlo estimate over wavelengths converges to 250 lx; check it over many wavelength samples.
  double sum = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto l = SampledWavelengths::sample_visible((i + 0.5) / n);
    sum += estimate_photometric(s->lights()[0]->sample_li({{0, 0, 0}, {0, 1, 0}}, {0.5f, 0.5f}, l)->radiance, l);
  }
  EXPECT_NEAR(sum / n, 250.0, 0.5);  // stratified over the wavelength domain: error well below 0.2 %

  const std::string rescaled =
      R"({"lights": [{"type": "goniometric", "file": "iso.ies", "position": [0, 2, 0], "flux": 1000}]})";
  EXPECT_NEAR(Scene::build(parse_scene(rescaled, (dir / "scene.json").string()))->lights()[0]->luminous_flux().value,
              1000.0, 1e-6);

  const std::string missing = R"({"lights": [{"type": "goniometric", "file": "nope.ies", "position": [0, 2, 0]}]})";
  try {
    parse_scene(missing, (dir / "scene.json").string());
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("lights[0].file"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad.ies") << "IESNA:LM-63-2002\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 10\n0 90 x\n0\n1 1 1\n";
  try {
    parse_scene(R"({"lights": [{"type": "goniometric", "file": "bad.ies", "position": [0, 2, 0]}]})",
                (dir / "scene.json").string());
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.ies:5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace candela
