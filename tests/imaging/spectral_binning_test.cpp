#include "imaging/spectral_binning.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace candela {
namespace {

TEST(imaging_SpectralBinning, ParsesVisibleRangeInto40BinsCentredOnOddFives) {
  const SpectralBinning b = SpectralBinning::parse("380:780:10");
  EXPECT_DOUBLE_EQ(b.start_nm(), 380.0);
  EXPECT_DOUBLE_EQ(b.end_nm(), 780.0);
  EXPECT_DOUBLE_EQ(b.step_nm(), 10.0);
  ASSERT_EQ(b.bin_count(), 40u);
  const auto centres = b.centres_nm();
  ASSERT_EQ(centres.size(), 40u);
  EXPECT_DOUBLE_EQ(centres.front(), 385.0);
  EXPECT_DOUBLE_EQ(centres[1], 395.0);
  EXPECT_DOUBLE_EQ(centres.back(), 775.0);
  const auto edges = b.edges_nm();
  ASSERT_EQ(edges.size(), 41u);
  EXPECT_DOUBLE_EQ(edges.front(), 380.0);
  EXPECT_DOUBLE_EQ(edges.back(), 780.0);
  EXPECT_DOUBLE_EQ(b.lower_edge_nm(3), 410.0);
  EXPECT_DOUBLE_EQ(b.upper_edge_nm(3), 420.0);
  EXPECT_EQ(b.to_string(), "380:780:10");
}

TEST(imaging_SpectralBinning, AcceptsFractionalValues) {
  const SpectralBinning b = SpectralBinning::parse("400.5:401.5:0.25");
  EXPECT_EQ(b.bin_count(), 4u);
  EXPECT_DOUBLE_EQ(b.centre_nm(0), 400.625);
  EXPECT_EQ(SpectralBinning::parse(b.to_string()), b);
}

TEST(imaging_SpectralBinning, FindsTheBinOfAWavelength) {
  const SpectralBinning b = SpectralBinning::parse("380:780:10");
  EXPECT_EQ(b.bin_of(380.0), 0u);
  EXPECT_EQ(b.bin_of(389.999), 0u);
  EXPECT_EQ(b.bin_of(390.0), 1u);
  EXPECT_EQ(b.bin_of(779.999), 39u);
  EXPECT_FALSE(b.bin_of(780.0).has_value());
  EXPECT_FALSE(b.bin_of(379.9).has_value());
}

void expect_rejected(const std::string& text, const std::string& reason) {
  try {
    (void)SpectralBinning::parse(text);
    ADD_FAILURE() << "\"" << text << "\" was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("\"" + text + "\""), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
  }
}

TEST(imaging_SpectralBinning, RejectsBadTextWithAMessage) {
  expect_rejected("780:380:10", "end must be greater than start");
  expect_rejected("a:b:c", "\"a\" is not a number");
  expect_rejected("380:780:0", "step must be positive");
  expect_rejected("380:780:-10", "step must be positive");
  expect_rejected("380:780:30", "whole number of steps");
  expect_rejected("380:780", "three fields");
  expect_rejected("380:780:10:5", "three fields");
  expect_rejected("380::10", "empty field");
  expect_rejected("0:780:10", "positive wavelength");
  expect_rejected("380:inf:10", "finite");
  expect_rejected("380:780:10nm", "not a number");
  expect_rejected("", "three fields");
  expect_rejected("300:1300:0.01", "more than");
}

TEST(imaging_SpectralBinning, ConstructorValidatesToo) {
  EXPECT_THROW(SpectralBinning(500.0, 400.0, 10.0), std::invalid_argument);
  EXPECT_NO_THROW(SpectralBinning(360.0, 830.0, 5.0));
  EXPECT_EQ(SpectralBinning(360.0, 830.0, 5.0).bin_count(), 94u);
}

}  // namespace
}  // namespace candela
