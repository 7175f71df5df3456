#include "materials/index_of_refraction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace candela {
namespace {

TEST(IndexOfRefraction, NamedGlassesMatchTheirDataSheets) {
  const auto bk7 = named_glass("BK7");
  ASSERT_TRUE(bk7.has_value());
  // Schott N-BK7 data sheet: n_d = 1.5168, V_d = 64.17.
  EXPECT_NEAR((*bk7)(587.6), 1.5168, 1e-4);
  EXPECT_NEAR(bk7->abbe_number(), 64.17, 0.05);
  EXPECT_TRUE(bk7->dispersive());
  EXPECT_GT((*bk7)(450.0), (*bk7)(550.0));  // normal dispersion
  EXPECT_GT((*bk7)(550.0), (*bk7)(650.0));
  EXPECT_EQ((*named_glass("N-BK7"))(500.0), (*bk7)(500.0));
  const auto silica = named_glass("fused silica");
  ASSERT_TRUE(silica.has_value());
  EXPECT_NEAR((*silica)(587.6), 1.4585, 1e-4);  // Malitson 1965
  EXPECT_FALSE(named_glass("unobtainium").has_value());
  std::cout << "[ figures  ] BK7: n(587.6 nm) " << (*bk7)(587.6) << ", V_d " << bk7->abbe_number()
            << "; fused silica: n(587.6 nm) " << (*silica)(587.6) << ", V_d " << silica->abbe_number() << "\n";
}

TEST(IndexOfRefraction, CauchyAndSellmeierFormulas) {
  const auto c = IndexOfRefraction::cauchy(1.5, 0.004);
  EXPECT_NEAR(c(500.0), 1.5 + 0.004 / 0.25, 1e-12);  // lambda in um
  EXPECT_TRUE(c.dispersive());
  EXPECT_FALSE(IndexOfRefraction::cauchy(1.4, 0.0).dispersive());
  const auto s = IndexOfRefraction::sellmeier({{1.0, 0.01}, {0.5, 100.0}});
  const double l2 = 0.6 * 0.6;
  EXPECT_NEAR(s(600.0), std::sqrt(1.0 + l2 / (l2 - 0.01) + 0.5 * l2 / (l2 - 100.0)), 1e-12);
  const auto k = IndexOfRefraction::constant(1.33);
  EXPECT_EQ(k(400.0), 1.33);
  EXPECT_FALSE(k.dispersive());
  EXPECT_TRUE(std::isinf(k.abbe_number()));
  const auto lambda = SampledWavelengths::sample_uniform(0.2);
  const SampledSpectrum n = s.sample(lambda);
  for (int i = 0; i < SampledSpectrum::kSize; ++i) EXPECT_FLOAT_EQ(n[i], static_cast<float>(s(lambda[i])));
}

TEST(IndexOfRefraction, AbbeNumberToCauchyFollowsKhrMaterialsDispersion) {
  for (double nd : {1.33, 1.5, 2.4})
    for (double vd : {20.0, 32.0, 59.0}) {
      const auto n = IndexOfRefraction::from_abbe(nd, vd);
      EXPECT_NEAR(n(kFraunhoferD), nd, 1e-12);
      EXPECT_NEAR(n.abbe_number(), vd, 1e-9);
      // The spec's closed form with its rounded constants (lambda in nm):
      // n = max(n_d + (n_d - 1) / V_d (523655 / lambda^2 - 1.5168), 1).
      for (double nm : {400.0, 500.0, 700.0}) {
        const double spec = std::max(nd + (nd - 1.0) / vd * (523655.0 / (nm * nm) - 1.5168), 1.0);
        EXPECT_NEAR(n(nm), spec, 1e-4) << nd << " " << vd << " " << nm;
      }
    }
  // glTF stores 20 / V_d; 0 means no dispersion.
  EXPECT_FALSE(IndexOfRefraction::from_gltf(1.5, 0.0).dispersive());
  EXPECT_EQ(IndexOfRefraction::from_gltf(1.5, 0.0)(450.0), 1.5);
  EXPECT_NEAR(IndexOfRefraction::from_gltf(1.5, 20.0 / 59.0)(450.0), IndexOfRefraction::from_abbe(1.5, 59.0)(450.0),
              1e-12);
  // The clamp to 1 for extreme dispersion.
  const auto extreme = IndexOfRefraction::from_abbe(1.02, 0.5);
  for (double nm = 360; nm <= 830; nm += 10) EXPECT_GE(extreme(nm), 1.0);
  EXPECT_FALSE(IndexOfRefraction::from_abbe(1.5, INFINITY).dispersive());
}

TEST(IndexOfRefraction, RejectsInvalidParameters) {
  const auto expect_message = [](auto&& make, const char* a, const char* b) {
    try {
      make();
      ADD_FAILURE() << "accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(a), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(b), std::string::npos) << e.what();
    }
  };
  expect_message([] { IndexOfRefraction::constant(0.0); }, "constant index of refraction", "n is");
  expect_message([] { IndexOfRefraction::constant(-1.5); }, "constant index of refraction", "n is");
  expect_message([] { IndexOfRefraction::constant(std::nan("")); }, "constant index of refraction", "n is");
  expect_message([] { IndexOfRefraction::cauchy(-3.0, 0.01); }, "cauchy", "n is");
  expect_message([] { IndexOfRefraction::cauchy(1.5, INFINITY); }, "cauchy", "B");
  expect_message([] { IndexOfRefraction::sellmeier({{1.0, -0.01}}); }, "sellmeier", "C1");
  expect_message(
      [] {
        IndexOfRefraction::sellmeier({{1.0, 0.01}, {0.5, 0.25}});
      },
      "sellmeier", "n is");  // pole at 500 nm
  expect_message([] { IndexOfRefraction::sellmeier({}); }, "sellmeier", "term");
  expect_message([] { IndexOfRefraction::from_abbe(1.5, 0.0); }, "abbe", "V_d");
  expect_message([] { IndexOfRefraction::from_abbe(0.9, 50.0); }, "abbe", "n_d");
  expect_message([] { IndexOfRefraction::from_gltf(1.5, -1.0); }, "gltf", "dispersion");
  expect_message([] { check_complex_ior({constant_spectrum(1.0), constant_spectrum(-1.0)}, "metal"); }, "metal", "k");
}

}  // namespace
}  // namespace candela
