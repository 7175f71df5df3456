// `candela spectrum blackbody:T` from 500 K to 50 000 K against the CIE 1931 Planckian locus computed here,
// independently of the library's spectrum integration: Planck's law (the test's own formula, c2 = h c / k from the
// 2019 SI) times the CIE 1931 2-degree colour-matching functions of the project's tables (spectral/cie_observer.h),
// summed at 1 nm steps over 360-830 nm (the tables' range; the rectangle rule at 1 nm on tables tabulated at 1 nm).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "spectral/cie_observer.h"
#include "support/run_command.h"

namespace candela {
namespace {

struct Xy {
  double x, y;
};

Xy planckian_locus(double kelvin) {
  const double c2 = 6.62607015e-34 * 299792458.0 / 1.380649e-23;  // m K
  double X = 0, Y = 0, Z = 0;
  for (int nm = 360; nm <= 830; ++nm) {
    const double lambda = nm * 1e-9;
    // Relative spectral radiance (the constant 2 h c^2 cancels in x and y).
    const double m = 1.0 / (std::pow(lambda, 5) * std::expm1(c2 / (lambda * kelvin)));
    X += m * cie_x_bar()(nm);
    Y += m * cie_y_bar()(nm);
    Z += m * cie_z_bar()(nm);
  }
  return {X / (X + Y + Z), Y / (X + Y + Z)};
}

nlohmann::json spectrum_json(const std::string& spec) {
  const auto r = test::run_candela("spectrum " + spec + " --json");
  EXPECT_EQ(r.exit_code, 0) << spec;
  return nlohmann::json::parse(r.out);
}

// The chromaticity within 1e-4 in x and y; the CCT it reports recovers the temperature within 1e-4 relative (the
// library minimises the (u, v) distance to its own locus, which agrees with this one to ~1e-6 in x, y) where it is
// defined. 500 K is the end of the CCT search range [500 K, 1e6 K]: there the CCT is reported as not available
// (JSON null, and a sentence in the text output), not as a wrong number.
TEST(BlackbodyLocus, SpectrumCommandFollowsThePlanckianLocusFrom500To50000K) {
  for (double t : {500.0, 1000.0, 1500.0, 2856.0, 4000.0, 6504.0, 10000.0, 20000.0, 50000.0}) {
    char spec[64];
    std::snprintf(spec, sizeof spec, "blackbody:%g", t);
    const auto j = spectrum_json(spec);
    const Xy exact = planckian_locus(t);
    const double x = j["x"].get<double>(), y = j["y"].get<double>();
    std::printf("[ figures  ] %7.0f K: candela x, y %.6f, %.6f; locus %.6f, %.6f; |dx| %.2g |dy| %.2g; CCT %s\n", t, x,
                y, exact.x, exact.y, std::abs(x - exact.x), std::abs(y - exact.y), j["cct_K"].dump().c_str());
    EXPECT_NEAR(x, exact.x, 1e-4) << t;
    EXPECT_NEAR(y, exact.y, 1e-4) << t;
    if (t > 500.0) {
      ASSERT_FALSE(j["cct_K"].is_null()) << t;
      EXPECT_NEAR(j["cct_K"].get<double>(), t, 1e-4 * t) << t;
      EXPECT_NEAR(j["duv"].get<double>(), 0.0, 1e-5) << t;
    } else {
      EXPECT_TRUE(j["cct_K"].is_null()) << t;
      const auto text = test::run_candela(std::string("spectrum ") + spec);
      EXPECT_EQ(text.exit_code, 0);
      EXPECT_NE(text.out.find("CCT                 n/a"), std::string::npos) << text.out;
      // Its efficacy, 4.19e-13 lm/W, is printed as such, not as 0.000.
      EXPECT_NEAR(j["efficacy_lm_per_W"].get<double>(), 4.19e-13, 0.01e-13);
      EXPECT_NE(text.out.find("luminous efficacy   4.19e-13 lm/W photopic"), std::string::npos) << text.out;
    }
  }
}

// CIE illuminant A: published chromaticity x = 0.44757, y = 0.40745 (CIE 15:2004). A is defined (CIE 15:2004) as
// Planck's law at 2848 K with c2 = 1.435e-2 m K, the same curve as a blackbody at 2848 * 1.438777 / 1.435 = 2855.5 K
// with today's c2 (hence its usual "2856 K"). blackbody:2856, blackbody at that equivalent temperature and the
// tabulated illuminant:A all agree with the published values within 2e-4.
TEST(BlackbodyLocus, IlluminantAMatchesItsPublishedChromaticity) {
  const double c2 = 6.62607015e-34 * 299792458.0 / 1.380649e-23;
  const double t_equivalent = 2848.0 * c2 / 1.435e-2;
  char spec[64];
  std::snprintf(spec, sizeof spec, "blackbody:%.6f", t_equivalent);
  for (const std::string& s : {std::string("blackbody:2856"), std::string(spec), std::string("illuminant:A")}) {
    const auto j = spectrum_json(s);
    std::printf("[ figures  ] %s: x, y %.6f, %.6f (published 0.44757, 0.40745)\n", s.c_str(), j["x"].get<double>(),
                j["y"].get<double>());
    EXPECT_NEAR(j["x"].get<double>(), 0.44757, 2e-4) << s;
    EXPECT_NEAR(j["y"].get<double>(), 0.40745, 2e-4) << s;
  }
  const Xy locus = planckian_locus(t_equivalent);
  EXPECT_NEAR(locus.x, 0.44757, 2e-4);
  EXPECT_NEAR(locus.y, 0.40745, 2e-4);
}

}  // namespace
}  // namespace candela
