#include "imaging/ocio_config.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "imaging/ocio_color_conversion.h"
#include "scratch_directory.h"
#include "spectral/rgb_color_space.h"

namespace candela {
namespace {

using test::ScratchDirectory;

// Sets or clears $OCIO for one test and restores it afterwards.
class ScopedOcioEnv {
 public:
  explicit ScopedOcioEnv(const char* value) {
    if (const char* old = std::getenv("OCIO")) saved_ = old;
    if (value) ::setenv("OCIO", value, 1);
    else ::unsetenv("OCIO");
  }
  ~ScopedOcioEnv() {
    if (saved_) ::setenv("OCIO", saved_->c_str(), 1);
    else ::unsetenv("OCIO");
  }

 private:
  std::optional<std::string> saved_;
};

TEST(imaging_OcioConfig, ShippedConfigValidatesAndHasTheFourDisplays) {
  const OcioConfigInfo info = inspect_ocio_config(bundled_ocio_config_path());  // runs Config::validate()
  EXPECT_EQ(info.default_display, "sRGB");
  ASSERT_EQ(info.displays.size(), 4u);
  EXPECT_EQ(info.displays[0].name, "sRGB");
  EXPECT_EQ(info.displays[1].name, "Rec.1886/Rec.709");
  EXPECT_EQ(info.displays[2].name, "Display P3");
  EXPECT_EQ(info.displays[3].name, "Rec.2100-PQ");
  const std::vector<std::string> sdr_views = {"Standard", "ACES 1.0 SDR"};
  for (int i = 0; i < 3; ++i) EXPECT_EQ(info.displays[static_cast<std::size_t>(i)].views, sdr_views);
  EXPECT_EQ(info.displays[3].views, (std::vector<std::string>{"Standard", "ACES 1.1 HDR 1000 nits"}));
  for (const char* cs : {"CIE-XYZ-D65", "ACES2065-1", "Linear Rec.709 (sRGB)", "Raw", "sRGB - Display",
                         "Display P3 - Display", "Rec.2100-PQ - Display"})
    EXPECT_NE(std::find(info.color_spaces.begin(), info.color_spaces.end(), cs), info.color_spaces.end()) << cs;
}

TEST(imaging_OcioConfig, ShippedConfigNeedsNoExternalFiles) {
  std::ifstream in(bundled_ocio_config_path());
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text.find("FileTransform"), std::string::npos);
  EXPECT_NE(text.find("search_path: \"\""), std::string::npos);
}

TEST(imaging_OcioConfig, ResolutionPrefersExplicitPathThenOcioEnvironment) {
  ScratchDirectory dir;
  const auto copy = dir / "copy.ocio";
  std::filesystem::copy_file(bundled_ocio_config_path(), copy);
  {
    ScopedOcioEnv env(nullptr);
    const auto found = resolve_ocio_config();
    EXPECT_TRUE(std::filesystem::exists(found)) << found;
    EXPECT_EQ(found.filename(), "candela.ocio");
    EXPECT_EQ(resolve_ocio_config(copy), copy);
  }
  {
    ScopedOcioEnv env(copy.c_str());
    EXPECT_EQ(resolve_ocio_config(), copy);
    EXPECT_EQ(resolve_ocio_config(bundled_ocio_config_path()), bundled_ocio_config_path());
  }
  {
    ScopedOcioEnv env((dir / "missing.ocio").c_str());
    EXPECT_THROW(resolve_ocio_config(), std::runtime_error);
  }
  EXPECT_THROW(resolve_ocio_config(dir / "missing.ocio"), std::runtime_error);
}

TEST(imaging_OcioConfig, BrokenConfigFailsToLoadNamingThePath) {
  ScratchDirectory dir;
  std::ofstream(dir / "bad.ocio") << "ocio_profile_version: 2.1\nroles: {default: nowhere}\n";
  try {
    inspect_ocio_config(dir / "bad.ocio");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.ocio"), std::string::npos) << e.what();
  }
}

TEST(imaging_OcioConfig, LinearRec709SpaceMatchesCandelasSrgbPrimaries) {
  const OcioColorConversion to_rgb(bundled_ocio_config_path(), "CIE-XYZ-D65", "Linear Rec.709 (sRGB)");
  for (const Xyz& xyz : {Xyz{0.9505, 1.0, 1.089}, Xyz{0.2, 0.5, 0.1}, Xyz{0.01, 0.02, 0.7}}) {
    const Rgb expected = linear_srgb().from_xyz(xyz);
    const auto got = to_rgb.apply({xyz.x, xyz.y, xyz.z});
    EXPECT_NEAR(got[0], expected.r, 1e-5);
    EXPECT_NEAR(got[1], expected.g, 1e-5);
    EXPECT_NEAR(got[2], expected.b, 1e-5);
  }
}

TEST(imaging_OcioConfig, Aces2065RoundTripsAndTakesD65WhiteToAcesWhite) {
  const OcioColorConversion to_aces(bundled_ocio_config_path(), "CIE-XYZ-D65", "ACES2065-1");
  const OcioColorConversion to_xyz(bundled_ocio_config_path(), "ACES2065-1", "CIE-XYZ-D65");
  const Xyz d65 = xyz_from_chromaticity({0.3127, 0.3290}, 1.0);
  const auto aces = to_aces.apply({d65.x, d65.y, d65.z});
  for (double v : aces) EXPECT_NEAR(v, 1.0, 2e-3);
  const auto back = to_xyz.apply(aces);
  EXPECT_NEAR(back[0], d65.x, 1e-5);
  EXPECT_NEAR(back[1], d65.y, 1e-5);
  EXPECT_NEAR(back[2], d65.z, 1e-5);
  EXPECT_THROW(OcioColorConversion(bundled_ocio_config_path(), "CIE-XYZ-D65", "Nope"), std::invalid_argument);
}

}  // namespace
}  // namespace candela
