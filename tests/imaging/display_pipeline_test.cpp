#include "imaging/display_pipeline.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>

#include "imaging/ocio_config.h"
#include "scratch_directory.h"
#include "spectral/rgb_color_space.h"

namespace candela {
namespace {

const Chromaticity kD65{0.3127, 0.3290};

XyzImage uniform(const Xyz& xyz, int w = 4, int h = 4) {
  XyzImage image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.set_xyz(x, y, xyz);
  return image;
}

DisplayPipeline pipeline(const std::string& display, const std::string& view, Exposure exposure) {
  return DisplayPipeline(bundled_ocio_config_path(), display, view, exposure);
}

// IEC 61966-2-1 encoding, to check OCIO's output against.
double srgb_encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

// SMPTE ST 2084 inverse EOTF of an absolute luminance.
double pq_encode(double cd_m2) {
  const double m1 = 2610.0 / 16384.0, m2 = 2523.0 / 4096.0 * 128.0, c1 = 3424.0 / 4096.0,
               c2 = 2413.0 / 4096.0 * 32.0, c3 = 2392.0 / 4096.0 * 32.0;
  const double y = std::pow(cd_m2 / 10000.0, m1);
  return std::pow((c1 + c2 * y) / (1.0 + c3 * y), m2);
}

TEST(imaging_DisplayPipeline, MidGreyThroughSrgbStandardIsCode118) {
  // D65 grey of 18 cd/m^2 at EV 0 is Y = 0.18 in the config's reference.
  const DisplayOutput out =
      pipeline("sRGB", "Standard", Exposure::manual(0.0)).render(uniform(xyz_from_chromaticity(kD65, 18.0)));
  EXPECT_DOUBLE_EQ(out.exposure_scale, 0.01);
  EXPECT_EQ(out.non_finite_values, 0u);
  for (std::uint8_t v : out.image.data()) EXPECT_EQ(v, 118);
  const DisplayEncoding enc =
      pipeline("sRGB", "Standard", Exposure::manual(0.0)).encode(uniform(xyz_from_chromaticity(kD65, 18.0)));
  for (float v : enc.rgb) EXPECT_NEAR(v, srgb_encode(0.18), 2e-4);  // 0.4614
}

TEST(imaging_DisplayPipeline, AutoExposureTakesTheGeometricMeanToMidGrey) {
  XyzImage image(2, 1);
  image.set_xyz(0, 0, xyz_from_chromaticity(kD65, 500.0));
  image.set_xyz(1, 0, xyz_from_chromaticity(kD65, 5000.0));
  const DisplayPipeline p = pipeline("sRGB", "Standard", Exposure::automatic());
  const DisplayEncoding enc = p.encode(image);
  EXPECT_NEAR(enc.exposure_scale * std::sqrt(500.0 * 5000.0), 0.18, 1e-12);
  EXPECT_NEAR(enc.exposure_ev, std::log2(enc.exposure_scale * 100.0), 1e-12);
  // sqrt(10) above and below mid grey.
  EXPECT_NEAR(enc.rgb[0], srgb_encode(0.18 / std::sqrt(10.0)), 5e-4);
  EXPECT_NEAR(enc.rgb[3], srgb_encode(0.18 * std::sqrt(10.0)), 5e-4);
  // A uniform image of any luminance comes out mid grey.
  const DisplayOutput grey = p.render(uniform(xyz_from_chromaticity(kD65, 12345.0)));
  for (std::uint8_t v : grey.image.data()) EXPECT_EQ(v, 118);
}

TEST(imaging_DisplayPipeline, D65WhiteAtReferenceIsFullWhiteOnEverySdrDisplay) {
  const XyzImage white = uniform(xyz_from_chromaticity(kD65, 100.0));  // 1.0 at EV 0
  for (const char* display : {"sRGB", "Rec.1886/Rec.709", "Display P3"}) {
    const DisplayOutput out = pipeline(display, "Standard", Exposure::manual(0.0)).render(white);
    for (std::uint8_t v : out.image.data()) EXPECT_EQ(v, 255) << display;
  }
}

TEST(imaging_DisplayPipeline, SrgbPrimariesAgreeWithCandelasLinearSrgb) {
  const DisplayPipeline p = pipeline("sRGB", "Standard", Exposure::manual(std::log2(100.0)));  // scale 1
  for (int c = 0; c < 3; ++c) {
    Rgb rgb;
    (c == 0 ? rgb.r : c == 1 ? rgb.g : rgb.b) = 0.5;
    const DisplayEncoding enc = p.encode(uniform(linear_srgb().to_xyz(rgb), 1, 1));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(enc.rgb[static_cast<std::size_t>(k)], k == c ? srgb_encode(0.5) : 0.0, 1e-3);
  }
}

TEST(imaging_DisplayPipeline, DisplayP3MatrixMatchesP3Primaries) {
  const RgbColorSpace p3("P3-D65", {0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}, kD65);
  const DisplayPipeline p = pipeline("Display P3", "Standard", Exposure::manual(std::log2(100.0)));
  for (int c = 0; c < 3; ++c) {
    Rgb rgb{0.1, 0.1, 0.1};
    (c == 0 ? rgb.r : c == 1 ? rgb.g : rgb.b) = 0.6;
    const DisplayEncoding enc = p.encode(uniform(p3.to_xyz(rgb), 1, 1));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(enc.rgb[static_cast<std::size_t>(k)], srgb_encode(k == c ? 0.6 : 0.1), 1e-4) << c << k;
  }
}

TEST(imaging_DisplayPipeline, PqStandardShowsAbsoluteLuminanceAtEvZero) {
  const DisplayPipeline p = pipeline("Rec.2100-PQ", "Standard", Exposure::manual(0.0));
  for (double cd : {100.0, 1000.0, 4000.0}) {
    const DisplayEncoding enc = p.encode(uniform(xyz_from_chromaticity(kD65, cd), 1, 1));
    for (float v : enc.rgb) EXPECT_NEAR(v, pq_encode(cd), 1e-3) << cd;
  }
}

TEST(imaging_DisplayPipeline, AcesViewsToneMapInsteadOfClipping) {
  const XyzImage grey = uniform(xyz_from_chromaticity(kD65, 0.18), 1, 1);
  const XyzImage bright = uniform(xyz_from_chromaticity(kD65, 4.0), 1, 1);
  const Exposure unit = Exposure::manual(std::log2(100.0));
  const DisplayPipeline standard = pipeline("sRGB", "Standard", unit);
  const DisplayPipeline aces = pipeline("sRGB", "ACES 1.0 SDR", unit);
  EXPECT_LT(aces.encode(grey).rgb[1], standard.encode(grey).rgb[1]);
  EXPECT_GE(standard.encode(bright).rgb[1], 1.0f);
  const float tone_mapped = aces.encode(bright).rgb[1];
  EXPECT_GT(tone_mapped, aces.encode(grey).rgb[1]);
  EXPECT_LT(tone_mapped, 0.999f);
  for (const char* display : {"Rec.1886/Rec.709", "Display P3"})
    EXPECT_NO_THROW(pipeline(display, "ACES 1.0 SDR", unit).render(bright)) << display;
  const float hdr = pipeline("Rec.2100-PQ", "ACES 1.1 HDR 1000 nits", unit).encode(bright).rgb[1];
  EXPECT_GT(hdr, pq_encode(100.0));
  EXPECT_LT(hdr, pq_encode(1000.0) + 1e-3);
}

TEST(imaging_DisplayPipeline, UnknownNamesListWhatIsAvailable) {
  try {
    pipeline("CRT", "Standard", {});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const char* name : {"\"CRT\"", "\"sRGB\"", "\"Rec.1886/Rec.709\"", "\"Display P3\"", "\"Rec.2100-PQ\""})
      EXPECT_NE(m.find(name), std::string::npos) << m;
  }
  try {
    pipeline("sRGB", "Filmic", {});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    for (const char* name : {"\"Filmic\"", "\"Standard\"", "\"ACES 1.0 SDR\""})
      EXPECT_NE(m.find(name), std::string::npos) << m;
  }
}

TEST(imaging_DisplayPipeline, EmptyNamesMeanTheConfigDefaults) {
  const DisplayPipeline p(bundled_ocio_config_path(), "", "");
  EXPECT_EQ(p.display(), "sRGB");
  EXPECT_EQ(p.view(), "Standard");
  EXPECT_TRUE(p.exposure().is_automatic());
}

TEST(imaging_DisplayPipeline, NonFiniteInputBecomesBlackAndIsCounted) {
  XyzImage image = uniform(xyz_from_chromaticity(kD65, 100.0), 2, 1);
  image.xyz_values()[0] = std::numeric_limits<float>::quiet_NaN();
  image.xyz_values()[1] = std::numeric_limits<float>::quiet_NaN();
  image.xyz_values()[2] = std::numeric_limits<float>::infinity();
  const DisplayOutput out = pipeline("sRGB", "Standard", Exposure::manual(0.0)).render(image);
  EXPECT_EQ(out.non_finite_values, 3u);
  EXPECT_EQ(out.image.pixel(0, 0), (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(out.image.pixel(1, 0), (std::array<std::uint8_t, 3>{255, 255, 255}));
  EXPECT_THROW(pipeline("sRGB", "Standard", {}).render(XyzImage()), std::invalid_argument);
}

TEST(imaging_DisplayPipeline, OcioEnvironmentVariableOverridesTheDefaultConfig) {
  test::ScratchDirectory dir;
  std::ifstream in(bundled_ocio_config_path());
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string from = "\n  sRGB:\n", to = "\n  Studio sRGB:\n";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), to);
  std::ofstream(dir / "renamed.ocio") << text;

  std::optional<std::string> saved;
  if (const char* old = std::getenv("OCIO")) saved = old;
  ::setenv("OCIO", (dir / "renamed.ocio").c_str(), 1);
  EXPECT_EQ(DisplayPipeline({}, "Studio sRGB", "Standard").config_path(), dir / "renamed.ocio");
  EXPECT_THROW(DisplayPipeline({}, "sRGB", "Standard"), std::invalid_argument);
  // An explicit path beats $OCIO.
  EXPECT_EQ(DisplayPipeline(bundled_ocio_config_path(), "sRGB", "Standard").display(), "sRGB");
  if (saved) ::setenv("OCIO", saved->c_str(), 1);
  else ::unsetenv("OCIO");
}

}  // namespace
}  // namespace candela
