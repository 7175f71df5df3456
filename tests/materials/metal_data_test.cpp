#include "materials/metal_data.h"

#include <gtest/gtest.h>

#include <iostream>

#include "materials/fresnel.h"

namespace candela {
namespace {

TEST(MetalData, TablesReproduceTheirSourceRows) {
  // Rows of the refractiveindex.info files (see metal_data.cpp).
  struct Row {
    const char* metal;
    double nm, n, k;
  };
  for (const Row& r :
       {Row{"Au", 548.6, 0.43, 2.455}, Row{"Ag", 495.9, 0.05, 3.093}, Row{"Cu", 616.8, 0.30, 3.205},
        Row{"Al", 516.6, 0.8734, 6.2418}, Row{"Au", 187.9, 1.28, 1.188}, Row{"Al", 1239.9, 1.3157, 12.245}}) {
    const auto m = metal_ior(r.metal);
    ASSERT_TRUE(m.has_value()) << r.metal;
    EXPECT_NEAR(m->eta(r.nm), r.n, 1e-9) << r.metal << " " << r.nm;
    EXPECT_NEAR(m->k(r.nm), r.k, 1e-9) << r.metal << " " << r.nm;
  }
  // Linear interpolation between rows: Au between 548.6 and 582.1 nm.
  const auto au = *metal_ior("Au");
  EXPECT_NEAR(au.eta(565.35), 0.5 * (0.43 + 0.29), 1e-9);
  EXPECT_NEAR(au.k(565.35), 0.5 * (2.455 + 2.863), 1e-9);
}

TEST(MetalData, NamesAndCoverage) {
  for (auto [a, b] :
       {std::pair{"Au", "gold"}, {"Ag", "silver"}, {"Cu", "copper"}, {"Al", "aluminium"}, {"Al", "aluminum"}}) {
    const auto x = metal_ior(a), y = metal_ior(b);
    ASSERT_TRUE(x && y);
    EXPECT_EQ(x->eta(500.0), y->eta(500.0));
    EXPECT_EQ(x->k(500.0), y->k(500.0));
    EXPECT_NO_THROW(check_complex_ior(*x, a));  // eta > 0, k >= 0, finite over 360-830 nm
  }
  EXPECT_FALSE(metal_ior("Fe").has_value());
  EXPECT_FALSE(metal_ior("").has_value());
}

TEST(MetalData, NormalIncidenceReflectancesLookLikeTheMetals) {
  const auto r = [](const char* metal, double nm) {
    const auto m = *metal_ior(metal);
    return fresnel_conductor(1.0f, static_cast<float>(m.eta(nm)), static_cast<float>(m.k(nm)));
  };
  // Silver and aluminium are bright across the visible; gold and copper reflect red far more than blue.
  for (double nm : {450.0, 550.0, 650.0}) {
    EXPECT_GT(r("Ag", nm), 0.9);
    EXPECT_GT(r("Al", nm), 0.85);
  }
  EXPECT_GT(r("Au", 650.0), r("Au", 450.0) + 0.4);
  EXPECT_GT(r("Cu", 650.0), r("Cu", 450.0) + 0.3);
  std::cout << "[ figures  ] normal-incidence reflectance at 450/550/650 nm:";
  for (const char* m : {"Au", "Ag", "Cu", "Al"})
    std::cout << " " << m << " " << r(m, 450.0) << "/" << r(m, 550.0) << "/" << r(m, 650.0);
  std::cout << "\n";
}

}  // namespace
}  // namespace candela
