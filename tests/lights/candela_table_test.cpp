#include "lights/candela_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace candela {
namespace {

TEST(CandelaTable, ValidatesTheFullGrid) {
  EXPECT_NO_THROW(CandelaTable({0, 360}, {0, 180}, {1, 1, 1, 1}));
  EXPECT_THROW(CandelaTable({0, 350}, {0, 180}, {1, 1, 1, 1}), std::invalid_argument);       // must reach 360
  EXPECT_THROW(CandelaTable({0, 360}, {0, 190}, {1, 1, 1, 1}), std::invalid_argument);       // gamma beyond 180
  EXPECT_THROW(CandelaTable({0, 360}, {90, 0}, {1, 1, 1, 1}), std::invalid_argument);        // decreasing
  EXPECT_THROW(CandelaTable({0, 360}, {0, 180}, {1, 1, 1}), std::invalid_argument);          // count
  EXPECT_THROW(CandelaTable({0, 360}, {0, 180}, {1, -1, 1, 1}), std::invalid_argument);      // negative
  EXPECT_THROW(CandelaTable({0, 360}, {0, 180}, {1, NAN, 1, 1}), std::invalid_argument);     // not finite
}

TEST(CandelaTable, SymmetriesNeedTheirPlanes) {
  const std::vector<double> g{0, 90};
  EXPECT_NO_THROW(CandelaTable::from_planes(CPlaneSymmetry::quadrant, {0, 90}, g, {1, 1, 2, 2}));
  EXPECT_THROW(CandelaTable::from_planes(CPlaneSymmetry::quadrant, {0, 45}, g, {1, 1, 2, 2}), std::invalid_argument);
  EXPECT_THROW(CandelaTable::from_planes(CPlaneSymmetry::plane_c0_c180, {0, 90}, g, {1, 1, 2, 2}),
               std::invalid_argument);
  EXPECT_THROW(CandelaTable::from_planes(CPlaneSymmetry::plane_c90_c270, {90, 180}, g, {1, 1, 2, 2}),
               std::invalid_argument);
  EXPECT_THROW(CandelaTable::from_planes(CPlaneSymmetry::none, {90, 180}, g, {1, 1, 2, 2}), std::invalid_argument);
  EXPECT_THROW(CandelaTable::from_planes(CPlaneSymmetry::rotational, {0, 90}, g, {1, 1, 2, 2}),
               std::invalid_argument);
  // The expanded quadrant table: planes 0, 90, 180, 270, 360.
  const CandelaTable t = CandelaTable::from_planes(CPlaneSymmetry::quadrant, {0, 90}, g, {1, 1, 2, 2});
  EXPECT_EQ(t.c_angles(), (std::vector<double>{0, 90, 180, 270, 360}));
  EXPECT_DOUBLE_EQ(t.intensity(180, 0), 1.0);
  EXPECT_DOUBLE_EQ(t.intensity(270, 0), 2.0);
}

TEST(CandelaTable, CellFluxIsExactForLinearInGamma) {
  // I = gamma (radians) on [0, pi], linear: int_0^pi g sin g dg = pi, times 2 pi.
  const CandelaTable t({0, 360}, {0, 180}, {0, std::numbers::pi, 0, std::numbers::pi});
  EXPECT_NEAR(t.luminous_flux(), 2.0 * std::numbers::pi * std::numbers::pi, 1e-12);
  EXPECT_NEAR(t.scaled(3.0).luminous_flux(), 6.0 * std::numbers::pi * std::numbers::pi, 1e-11);
  EXPECT_DOUBLE_EQ(t.max_intensity(), std::numbers::pi);
}

}  // namespace
}  // namespace candela
