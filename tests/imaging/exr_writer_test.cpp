#include "imaging/exr_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "imaging/exr_reader.h"
#include "imaging/exr_spectral_layout.h"
#include "scratch_directory.h"
#include "spectral/rgb_color_space.h"

namespace candela {
namespace {

using test::ScratchDirectory;

// A 3 x 2 image whose every value is distinct and known.
XyzImage known_image() {
  XyzImage image(3, 2, SpectralBinning::parse("500:600:50"));  // centres 525, 575
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const double base = 10.0 * (y * 3 + x + 1);
      image.set_xyz(x, y, {base + 0.25, base + 0.5, base + 0.75});
      image.spectrum(x, y)[0] = static_cast<float>(base / 1000.0);
      image.spectrum(x, y)[1] = static_cast<float>(base / 500.0);
    }
  return image;
}

TEST(imaging_ExrSpectralLayout, NamesChannelsWithDecimalCommaAndSixDecimals) {
  EXPECT_EQ(spectral_channel_name(550.0), "S0.550,000000nm");
  EXPECT_EQ(spectral_channel_name(385.0), "S0.385,000000nm");
  EXPECT_EQ(spectral_channel_name(400.125), "S0.400,125000nm");
  EXPECT_EQ(spectral_channel_wavelength_nm("S0.550,000000nm"), 550.0);
  EXPECT_EQ(spectral_channel_wavelength_nm("S0.400.5nm"), 400.5);
  EXPECT_FALSE(spectral_channel_wavelength_nm("Y").has_value());
  EXPECT_FALSE(spectral_channel_wavelength_nm("S1.550,000000nm").has_value());
}

TEST(imaging_ExrWriter, RoundTripsChannelsValuesAndAttributes) {
  ScratchDirectory dir;
  const auto path = dir / "known.exr";
  const XyzImage image = known_image();
  RenderMetadata meta;
  meta.samples_per_pixel = 256;
  meta.integrator = "path";
  meta.render_time_seconds = 12.5;
  meta.seed = 18446744073709551615ull;
  meta.scene_file = "scenes/cornell.json";
  meta.extra["candela.camera"] = "pinhole";
  const ExrWriteResult result = write_exr(path, image, meta);
  EXPECT_EQ(result.non_finite_values, 0u);

  const ExrChannels exr = read_exr_channels(path);
  EXPECT_EQ(exr.width, 3);
  EXPECT_EQ(exr.height, 2);
  std::vector<std::string> names;
  for (const auto& [name, values] : exr.channels) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"B", "G", "R", "S0.525,000000nm", "S0.575,000000nm", "X", "Y", "Z"}));
  for (const auto& [name, type] : exr.pixel_types) EXPECT_EQ(type, "FLOAT") << name;

  const auto& m = linear_srgb().xyz_to_rgb_matrix().m;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * 3 + x);
      const Xyz v = image.xyz(x, y);
      EXPECT_EQ(exr.channels.at("X")[i], static_cast<float>(v.x));
      EXPECT_EQ(exr.channels.at("Y")[i], static_cast<float>(v.y));
      EXPECT_EQ(exr.channels.at("Z")[i], static_cast<float>(v.z));
      EXPECT_EQ(exr.channels.at("S0.525,000000nm")[i], image.spectrum(x, y)[0]);
      EXPECT_EQ(exr.channels.at("S0.575,000000nm")[i], image.spectrum(x, y)[1]);
      const char* rgb[3] = {"R", "G", "B"};
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(exr.channels.at(rgb[c])[i], m[c][0] * v.x + m[c][1] * v.y + m[c][2] * v.z, 1e-4 * v.y);
    }

  const auto& a = exr.attributes;
  const auto& t = exr.attribute_types;
  EXPECT_EQ(a.at("spectralLayoutVersion"), "1.0");
  EXPECT_EQ(a.at("emissiveUnits"), "W.m^-2.sr^-1");
  EXPECT_EQ(a.at("candela.units.spectral"), kSpectralUnits);
  EXPECT_EQ(a.at("candela.units.XYZ"), kXyzUnits);
  EXPECT_EQ(a.at("candela.units.RGB"), kRgbUnits);
  EXPECT_EQ(a.at("candela.spectral.binning"), "500:600:50");
  EXPECT_EQ(a.at("candela.samplesPerPixel"), "256");
  EXPECT_EQ(t.at("candela.samplesPerPixel"), "int");
  EXPECT_EQ(a.at("candela.renderTimeSeconds"), "12.5");
  EXPECT_EQ(t.at("candela.renderTimeSeconds"), "double");
  EXPECT_EQ(a.at("candela.seed"), "18446744073709551615");
  EXPECT_EQ(a.at("candela.integrator"), "path");
  EXPECT_EQ(a.at("candela.sceneFile"), "scenes/cornell.json");
  EXPECT_EQ(a.at("candela.camera"), "pinhole");
  EXPECT_EQ(a.at("whiteLuminance"), "1");
  EXPECT_EQ(t.at("chromaticities"), "chromaticities");
  EXPECT_EQ(a.at("software").rfind("Candela ", 0), 0u);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"known.exr"});  // no temporary left behind
}

TEST(imaging_ExrWriter, WritesNoSpectralAttributesWithoutALayer) {
  ScratchDirectory dir;
  XyzImage image(2, 2);
  image.set_xyz(0, 0, {1, 1, 1});
  write_exr(dir / "xyz.exr", image);
  const ExrChannels exr = read_exr_channels(dir / "xyz.exr");
  EXPECT_EQ(exr.channels.size(), 6u);
  EXPECT_EQ(exr.attributes.count("spectralLayoutVersion"), 0u);
  EXPECT_EQ(exr.attributes.count("candela.samplesPerPixel"), 0u);
}

TEST(imaging_ExrWriter, KeepsAMillionCandelasPerSquareMetre) {
  // 1e6 cd/m^2 is far beyond half's 65504: only 32-bit floats keep it.
  ScratchDirectory dir;
  XyzImage image(70, 70);  // more rows than one conversion strip
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 70; ++x) image.set_xyz(x, y, {950456.0, 1.0e6 + x, 1088754.0 + y});
  write_exr(dir / "sun.exr", image);
  const ExrChannels exr = read_exr_channels(dir / "sun.exr");
  EXPECT_EQ(exr.channels.at("Y")[0], 1.0e6f);
  EXPECT_EQ(exr.channels.at("Y")[69], 1.0e6f + 69.0f);
  EXPECT_EQ(exr.channels.at("Z")[69 * 70], 1088754.0f + 69.0f);
  EXPECT_NEAR(exr.channels.at("R")[0], 1.0e6f, 1.0e6f * 1e-3);  // D65 white: R = G = B = Y
  for (const auto& [name, values] : exr.channels)
    for (float v : values) ASSERT_TRUE(std::isfinite(v)) << name;
}

TEST(imaging_ExrWriter, ReplacesNonFiniteValuesByZeroAndCountsThem) {
  ScratchDirectory dir;
  XyzImage image(2, 1, std::vector<double>{550.0});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  image.set_xyz(0, 0, {1.0, 2.0, 3.0});
  image.xyz_values()[3] = nan;  // pixel 1: X = NaN, Y = inf
  image.xyz_values()[4] = inf;
  image.spectrum(0, 0)[0] = -inf;
  const ExrWriteResult result = write_exr(dir / "nan.exr", image);
  EXPECT_EQ(result.non_finite_values, 3u);
  const ExrChannels exr = read_exr_channels(dir / "nan.exr");
  EXPECT_EQ(exr.channels.at("X")[1], 0.0f);
  EXPECT_EQ(exr.channels.at("Y")[1], 0.0f);
  EXPECT_EQ(exr.channels.at("Y")[0], 2.0f);
  EXPECT_EQ(exr.channels.at("S0.550,000000nm")[0], 0.0f);
  for (const auto& [name, values] : exr.channels)
    for (float v : values) EXPECT_TRUE(std::isfinite(v)) << name;
}

TEST(imaging_ExrWriter, ThrowsNamingThePathAndLeavesNoFileWhenTheDirectoryIsUnwritable) {
  ScratchDirectory dir;
  const XyzImage image = known_image();
  // Missing directory, and a "directory" that is a regular file: unwritable even as root.
  std::ofstream(dir / "plain-file") << "x";
  for (const auto& path : {dir / "missing" / "out.exr", dir / "plain-file" / "out.exr"}) {
    try {
      write_exr(path, image);
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain-file"});
}

TEST(imaging_ExrWriter, RejectsClashingMetadataAndEmptyImages) {
  ScratchDirectory dir;
  RenderMetadata meta;
  meta.extra["channels"] = "oops";
  EXPECT_THROW(write_exr(dir / "a.exr", known_image(), meta), std::invalid_argument);
  meta.extra = {{"candela.units.XYZ", "lm"}};
  EXPECT_THROW(write_exr(dir / "a.exr", known_image(), meta), std::invalid_argument);
  meta.extra = {{"candela.integrator", "x"}};
  meta.integrator = "path";
  EXPECT_THROW(write_exr(dir / "a.exr", known_image(), meta), std::invalid_argument);
  EXPECT_THROW(write_exr(dir / "a.exr", XyzImage()), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(imaging_ExrWriter, ReplacesAnExistingFile) {
  ScratchDirectory dir;
  std::ofstream(dir / "out.exr") << "old";
  write_exr(dir / "out.exr", known_image());
  EXPECT_EQ(read_exr_channels(dir / "out.exr").width, 3);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.exr"});
}

}  // namespace
}  // namespace candela
