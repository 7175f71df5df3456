#include "imaging/xyz_image.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace candela {
namespace {

TEST(imaging_XyzImage, StartsBlackWithTheGivenSize) {
  const XyzImage image(4, 3);
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 3);
  EXPECT_EQ(image.pixel_count(), 12u);
  EXPECT_EQ(image.xyz_values().size(), 36u);
  EXPECT_FALSE(image.has_spectral());
  EXPECT_EQ(image.spectrum(1, 1).size(), 0u);
  for (float v : image.xyz_values()) EXPECT_EQ(v, 0.0f);
}

TEST(imaging_XyzImage, StoresPixelsRowMajorInterleaved) {
  XyzImage image(3, 2);
  image.set_xyz(2, 1, {1.0, 2.0, 3.0});
  const Xyz v = image.xyz(2, 1);
  EXPECT_EQ(v.x, 1.0);
  EXPECT_EQ(v.y, 2.0);
  EXPECT_EQ(v.z, 3.0);
  EXPECT_EQ(image.xyz_values()[3 * (1 * 3 + 2) + 1], 2.0f);
}

TEST(imaging_XyzImage, HoldsASpectralLayerPerPixel) {
  XyzImage image(2, 2, SpectralBinning::parse("400:700:100"));
  ASSERT_TRUE(image.has_spectral());
  ASSERT_EQ(image.bin_count(), 3u);
  EXPECT_EQ(image.bin_centres_nm()[0], 450.0);
  ASSERT_TRUE(image.binning().has_value());
  EXPECT_EQ(image.binning()->to_string(), "400:700:100");
  image.spectrum(1, 0)[2] = 5.0f;
  EXPECT_EQ(image.spectral_values()[(0 * 2 + 1) * 3 + 2], 5.0f);
  EXPECT_EQ(image.spectrum(1, 0).size(), 3u);
}

TEST(imaging_XyzImage, RejectsBadSizesAndWavelengths) {
  EXPECT_THROW(XyzImage(0, 5), std::invalid_argument);
  EXPECT_THROW(XyzImage(5, -1), std::invalid_argument);
  EXPECT_THROW(XyzImage(2, 2, std::vector<double>{500.0, 400.0}), std::invalid_argument);
  EXPECT_THROW(XyzImage(2, 2, std::vector<double>{-1.0}), std::invalid_argument);
  EXPECT_FALSE(XyzImage(2, 2, std::vector<double>{}).has_spectral());
  EXPECT_TRUE(XyzImage().empty());
}

}  // namespace
}  // namespace candela
