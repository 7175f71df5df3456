// A job needing more memory than the machine has fails before it starts, with
// the estimate in the message and exit code 2, and writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/memory_check.h"
#include "integrators/film.h"
#include "integrators/photon_tracer.h"
#include "support/run_command.h"

namespace candela {
namespace {

namespace fs = std::filesystem;

const std::string kCornell = std::string(CANDELA_SOURCE_DIR) + "/scenes/cornell-box.json";

TEST(MemoryLimit, AHugeFilmFailsBeforeTheRender) {
  const fs::path exr = fs::path(testing::TempDir()) / "candela_memory_film.exr";
  fs::remove(exr);
  // 65536 x 65536 pixels with 400 spectral bins: 8080 B a pixel, 31.6 TiB.
  const auto r = test::run_candela(
      "render " + kCornell + " --resolution 65536x65536 --spectral 380:780:1 --spp 1 -o " + exr.string(), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("candela render: this render needs 32320.0 GiB: the film 32320.0 GiB (65536x65536 pixels x "
                       "8080 B: 400 spectral bins), but the machine has "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" available; lower --resolution or --spectral\n"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(exr));
}

TEST(MemoryLimit, SppmFilmAndPhotonMapsAreCounted) {
  const auto available = available_memory_bytes();
  ASSERT_TRUE(available.has_value());
  const fs::path exr = fs::path(testing::TempDir()) / "candela_memory_sppm.exr";
  fs::remove(exr);
  const auto sppm = test::run_candela(
      "render " + kCornell + " --integrator sppm --resolution 65536x65536 --spp 1 -o " + exr.string(), true);
  EXPECT_EQ(sppm.exit_code, 2) << sppm.out;
  // The film alone is checked first, before the scene is built.
  EXPECT_NE(sppm.out.find("the film 320.0 GiB (65536x65536 pixels x 80 B)"), std::string::npos) << sppm.out;
  EXPECT_FALSE(fs::exists(exr));

  // 2^33 photons a pass, 2 x 32 B each: 512 GiB.
  if (*available > (std::uint64_t{600} << 30)) GTEST_SKIP() << "the machine has more than 600 GiB";
  const fs::path caustic = fs::path(testing::TempDir()) / "candela_memory_caustic.json";
  std::ofstream(caustic) << R"({
    "camera": {"position": [0, 1, 3], "look_at": [0, 1, 0], "resolution": [4, 4]},
    "materials": {"glass": {"type": "dielectric", "ior": 1.5}, "white": {"type": "lambert", "reflectance": 0.8}},
    "shapes": [{"type": "sphere", "center": [0, 1, 0], "radius": 0.3, "material": "glass"},
               {"type": "rectangle", "corner": [-2, 0, -2], "edge1": [0, 0, 4], "edge2": [4, 0, 0], "material": "white"}],
    "lights": [{"type": "point", "position": [0, 2, 0], "intensity": 100}]
  })";
  const auto photon = test::run_candela("render " + caustic.string() +
                                            " --integrator photon --photons 4294967296 --caustic-photons 4294967296 "
                                            "--spp 1 -o " + exr.string(),
                                        true);
  EXPECT_EQ(photon.exit_code, 2) << photon.out;
  EXPECT_NE(photon.out.find("the photon maps 512.0 GiB (8589934592 photons per pass x 2 x 32 B)"), std::string::npos)
      << photon.out;
  EXPECT_NE(photon.out.find("lower --photons or --caustic-photons"), std::string::npos) << photon.out;
  EXPECT_FALSE(fs::exists(exr));
}

TEST(MemoryLimit, EstimatesAndTheCheck) {
  EXPECT_EQ(Film::bytes_per_pixel(0), 80u);  // 40 B of sums, 24 B of splats, 16 B of image
  EXPECT_EQ(Film::bytes_per_pixel(40), 80u + 40u * 20u);
  EXPECT_EQ(photon_map_bytes(1000), 64000u);
  EXPECT_EQ(format_bytes(std::uint64_t{3} << 29), "1.5 GiB");
  EXPECT_EQ(format_bytes(std::uint64_t{5} << 20), "5.0 MiB");
  EXPECT_NO_THROW(check_memory({{"the film", 100, "x", "--resolution"}}, 100, "this render"));
  EXPECT_NO_THROW(check_memory({{"the film", 100, "x", "--resolution"}}, std::nullopt, "this render"));
  try {
    check_memory({{"the film", std::uint64_t{3} << 30, "a", "--resolution"}, {"the maps", std::uint64_t{1} << 20, "b", "--photons"}},
                 std::uint64_t{1} << 30, "this render");
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    // The small need is left out of the message (under a tenth of the total).
    EXPECT_STREQ(e.what(),
                 "this render needs 3.0 GiB: the film 3.0 GiB (a), but the machine has 1.0 GiB available; lower "
                 "--resolution");
  }
}

}  // namespace
}  // namespace candela
