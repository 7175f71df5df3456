#include "materials/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "materials/metal_data.h"

namespace candela {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(FresnelDielectric, NormalIncidenceIsTheSquaredRatio) {
  for (float n : {1.0f, 1.333f, 1.5f, 2.42f, 0.75f}) {
    const double r = (n - 1.0) / (n + 1.0);
    EXPECT_NEAR(fresnel_dielectric(1.0f, n), r * r, 1e-7) << n;
    EXPECT_NEAR(fresnel_dielectric(-1.0f, n), r * r, 1e-7) << n;  // the same from inside
  }
  EXPECT_NEAR(fresnel_dielectric(1.0f, 1.5f), 0.04, 1e-7);
  EXPECT_FLOAT_EQ(fresnel_dielectric(0.0f, 1.5f), 1.0f);  // grazing
}

TEST(FresnelDielectric, TotalInternalReflectionBeyondTheCriticalAngle) {
  const float n = 1.5f;
  const double critical = std::asin(1.0 / n);  // 41.81 deg
  for (double d : {0.01, 0.5, 5.0, 30.0}) {
    const double inside = critical + d * kDeg;
    if (inside < std::numbers::pi / 2) {
      EXPECT_EQ(fresnel_dielectric(-static_cast<float>(std::cos(inside)), n), 1.0f);
    }
    const float below = fresnel_dielectric(-static_cast<float>(std::cos(critical - d * kDeg)), n);
    EXPECT_LT(below, 1.0f) << d;
    EXPECT_GT(below, 0.0f) << d;
  }
  // From outside there is no critical angle.
  EXPECT_LT(fresnel_dielectric(static_cast<float>(std::cos(80.0 * kDeg)), n), 1.0f);
  // Rising monotonically toward 1 as the critical angle is approached from inside.
  float previous = 0.0f;
  for (double t = 0.0; t < critical; t += 0.01) {
    const float f = fresnel_dielectric(-static_cast<float>(std::cos(t)), n);
    EXPECT_GE(f, previous);
    previous = f;
  }
}

TEST(FresnelDielectric, BrewsterAngleAndReversibility) {
  for (double n : {1.33, 1.5, 2.0}) {
    // At Brewster's angle tan(theta_B) = n the parallel reflectance vanishes and
    // theta_i + theta_t = 90 deg, so F = r_perp^2 / 2 = cos^2(2 theta_B) / 2 (Born & Wolf, section 1.5.3).
    const double tb = std::atan(n);
    EXPECT_NEAR(fresnel_dielectric(static_cast<float>(std::cos(tb)), static_cast<float>(n)),
                0.5 * std::cos(2 * tb) * std::cos(2 * tb), 1e-6);
    // The reflectance is the same for the reversed ray (Stokes relations).
    for (double ti : {10.0, 40.0, 70.0, 89.0}) {
      const double t = std::asin(std::sin(ti * kDeg) / n);
      EXPECT_NEAR(fresnel_dielectric(static_cast<float>(std::cos(ti * kDeg)), static_cast<float>(n)),
                  fresnel_dielectric(-static_cast<float>(std::cos(t)), static_cast<float>(n)), 2e-5);  // float cosines
    }
  }
}

// The conductor reflectance written with real arithmetic (pbrt-v3's
// FrConductor(), after the derivation in S. Lagarde, "Memo on Fresnel
// equations", 2013, from Born & Wolf): an implementation independent of the
// complex one under test.
double conductor_reference(double c, double eta, double k) {
  const double cos2 = c * c, sin2 = 1.0 - cos2;
  const double t0 = eta * eta - k * k - sin2;
  const double a2b2 = std::sqrt(t0 * t0 + 4.0 * eta * eta * k * k);
  const double t1 = a2b2 + cos2;
  const double a = std::sqrt(0.5 * (a2b2 + t0));
  const double t2 = 2.0 * c * a;
  const double rs = (t1 - t2) / (t1 + t2);
  const double t3 = cos2 * a2b2 + sin2 * sin2;
  const double t4 = t2 * sin2;
  const double rp = rs * (t3 - t4) / (t3 + t4);
  return 0.5 * (rp + rs);
}

TEST(FresnelConductor, GoldAt550nmMatchesAnIndependentFormula) {
  const ComplexIor au = *metal_ior("Au");
  const double eta = au.eta(550.0), k = au.k(550.0);
  // Normal incidence: R = ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) (Born & Wolf, section 14.2).
  const double r0 = ((eta - 1) * (eta - 1) + k * k) / ((eta + 1) * (eta + 1) + k * k);
  EXPECT_NEAR(fresnel_conductor(1.0f, static_cast<float>(eta), static_cast<float>(k)), r0, 1e-6);
  for (double t : {0.0, 30.0, 60.0, 75.0, 85.0, 89.0, 89.9}) {
    const double c = std::cos(t * kDeg);
    EXPECT_NEAR(fresnel_conductor(static_cast<float>(c), static_cast<float>(eta), static_cast<float>(k)),
                conductor_reference(c, eta, k), 2e-6)
        << t;
  }
  EXPECT_FLOAT_EQ(fresnel_conductor(0.0f, static_cast<float>(eta), static_cast<float>(k)), 1.0f);
  std::cout << "[ figures  ] Au at 550 nm: eta " << eta << ", k " << k << ", R(0 deg) " << r0 << ", R(60 deg) "
            << conductor_reference(0.5, eta, k) << "\n";
}

TEST(FresnelConductor, ReducesToTheDielectricWithoutAbsorptionAndStaysInUnitRange) {
  for (double t = 0.0; t < 90.0; t += 7.5) {
    const float c = static_cast<float>(std::cos(t * kDeg));
    EXPECT_NEAR(fresnel_conductor(c, 1.5f, 0.0f), fresnel_dielectric(c, 1.5f), 1e-6) << t;
    for (float eta : {0.05f, 0.2f, 1.0f, 3.0f})
      for (float k : {0.0f, 0.5f, 3.0f, 10.0f, 1e4f}) {
        const float f = fresnel_conductor(c, eta, k);
        EXPECT_GE(f, 0.0f);
        EXPECT_LE(f, 1.0f);
        EXPECT_NEAR(f, conductor_reference(c, eta, k), 2e-5) << eta << " " << k << " " << t;
      }
  }
  // The spectral overloads are the scalar ones per wavelength.
  const SampledSpectrum eta({0.2f, 0.5f, 1.1f, 1.5f}), k({3.0f, 2.0f, 0.5f, 0.0f});
  const SampledSpectrum f = fresnel_conductor(0.7f, eta, k), g = fresnel_dielectric(0.7f, eta);
  for (int i = 0; i < SampledSpectrum::kSize; ++i) {
    EXPECT_EQ(f[i], fresnel_conductor(0.7f, eta[i], k[i]));
    EXPECT_EQ(g[i], fresnel_dielectric(0.7f, eta[i]));
  }
}

}  // namespace
}  // namespace candela
