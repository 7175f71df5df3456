#include "imaging/exposure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace candela {
namespace {

TEST(imaging_Exposure, LogAverageIsTheGeometricMeanOfPositiveFiniteLuminances) {
  XyzImage image(2, 3);
  const double ys[6] = {1.0, 100.0, 10.0, 0.0, -5.0, std::numeric_limits<double>::quiet_NaN()};
  for (int i = 0; i < 6; ++i) image.set_xyz(i % 2, i / 2, {0.0, ys[i], 0.0});
  EXPECT_NEAR(log_average_luminance(image), 10.0, 1e-9);  // (1 * 100 * 10)^(1/3)
  EXPECT_EQ(log_average_luminance(XyzImage(2, 2)), 0.0);
}

TEST(imaging_Exposure, AutomaticMapsTheGeometricMeanToMiddleGrey) {
  XyzImage image(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) image.set_xyz(x, y, {0.0, std::pow(2.0, x + 4 * y), 0.0});
  const double mean = log_average_luminance(image);
  EXPECT_NEAR(mean, std::pow(2.0, 7.5), 1e-9);
  const double scale = Exposure::automatic().scale_for(image);
  EXPECT_NEAR(mean * scale, 0.18, 1e-12);
  EXPECT_TRUE(Exposure().is_automatic());
  // Black image: falls back to EV 0.
  EXPECT_DOUBLE_EQ(Exposure::automatic().scale_for(XyzImage(1, 1)), 0.01);
}

TEST(imaging_Exposure, ManualEvZeroMapsAHundredCandelasToOne) {
  const XyzImage image(1, 1);
  EXPECT_DOUBLE_EQ(Exposure::manual(0.0).scale_for(image), 0.01);
  EXPECT_DOUBLE_EQ(Exposure::manual(1.0).scale_for(image), 0.02);
  EXPECT_DOUBLE_EQ(Exposure::manual(-2.0).scale_for(image), 0.0025);
  EXPECT_NEAR(Exposure::ev_of_scale(0.04), 2.0, 1e-12);
}

TEST(imaging_Exposure, ParsesAutoAndStops) {
  EXPECT_TRUE(Exposure::parse("auto").is_automatic());
  EXPECT_DOUBLE_EQ(Exposure::parse("+1.5").ev(), 1.5);
  EXPECT_DOUBLE_EQ(Exposure::parse("-2").ev(), -2.0);
  EXPECT_EQ(Exposure::parse("-2").to_string(), "-2");
  EXPECT_EQ(Exposure::automatic().to_string(), "auto");
  EXPECT_THROW(Exposure::parse("bright"), std::invalid_argument);
  EXPECT_THROW(Exposure::parse(""), std::invalid_argument);
  EXPECT_THROW(Exposure::parse("nan"), std::invalid_argument);
  EXPECT_THROW(Exposure::manual(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
}  // namespace candela
