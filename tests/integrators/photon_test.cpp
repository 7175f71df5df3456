#include "integrators/photon.h"

#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "support/test_random.h"

namespace candela {
namespace {

// Angle between unit vectors, accurate for small angles too (acos is not).
double angle_between(const glm::vec3& a, const glm::vec3& b) {
  const glm::dvec3 x(a), y(b);
  return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}

glm::vec3 random_direction(test::TestRandom& rng) {
  const double z = 2.0 * rng.uniform() - 1.0, phi = 2.0 * M_PI * rng.uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return glm::normalize(glm::vec3(glm::dvec3(r * std::cos(phi), r * std::sin(phi), z)));
}

// Directions on and next to the poles, the equator and the folds of the map.
std::vector<glm::vec3> special_directions(test::TestRandom& rng) {
  std::vector<glm::vec3> out;
  for (int a = 0; a < 3; ++a) {
    for (float s : {-1.0f, 1.0f}) {
      glm::vec3 d(0.0f);
      d[a] = s;
      out.push_back(d);
    }
  }
  for (int i = 0; i < 20000; ++i) {
    glm::vec3 d = random_direction(rng);
    const float eps = static_cast<float>(1e-6 * rng.uniform());
    switch (i % 5) {
      case 0: d.z = 0.0f; break;                    // the equator (the diamond's edge)
      case 1: d.z = std::copysign(eps, d.z); break;  // just off it
      case 2: d.x = 0.0f; break;                    // the fold lines x = 0 and y = 0 in the lower half
      case 3: d.y = std::copysign(eps, d.y); break;
      default: d = glm::vec3(eps * d.x, eps * d.y, d.z < 0.0f ? -1.0f : 1.0f); break;  // near a pole
    }
    out.push_back(glm::normalize(d));
  }
  return out;
}

TEST(Photon, FitsIn32Bytes) {
  static_assert(sizeof(Photon) <= 32);
  static_assert(kSpectrumSamples == 4);
  EXPECT_EQ(sizeof(Photon), 32u);
}

TEST(Photon, OctahedralRoundTripWithinTheDocumentedBound) {
  test::TestRandom rng(11);
  std::vector<glm::vec3> dirs = special_directions(rng);
  for (int i = 0; i < 1000000; ++i) dirs.push_back(random_direction(rng));
  double worst = 0.0;
  for (const glm::vec3& d : dirs) {
    const std::uint32_t code = encode_octahedral15(d);
    ASSERT_LT(code, 181u * 181u);
    const glm::vec3 back = decode_octahedral15(code);
    EXPECT_NEAR(glm::length(back), 1.0f, 1e-6f);
    worst = std::max(worst, angle_between(d, back));
  }
  EXPECT_LE(worst, kOctahedral15MaxError);
  EXPECT_GT(worst, 0.8 * kOctahedral15MaxError);  // the documented bound is not loose
}

TEST(Photon, NormalCodeRoundTripWithinTheDocumentedBound) {
  test::TestRandom rng(13);
  std::vector<glm::vec3> dirs = special_directions(rng);
  for (int i = 0; i < 1000000; ++i) dirs.push_back(random_direction(rng));
  double worst = 0.0;
  for (const glm::vec3& d : dirs) {
    const std::uint32_t code = encode_octahedral14(d);
    ASSERT_LT(code, 1u << 14);
    worst = std::max(worst, angle_between(d, decode_octahedral14(code)));
  }
  std::printf("14-bit normal code: worst round-trip error %.5f rad\n", worst);
  EXPECT_LE(worst, kOctahedral14MaxError);
  EXPECT_GT(worst, 0.8 * kOctahedral14MaxError);
}

TEST(Photon, HeroOnlyFlagIsKeptApartFromDirectionsAndAxis) {
  const glm::vec3 wi = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f)), n(0.0f, 0.0f, 1.0f);
  Photon p = make_photon({0.0f, 0.0f, 0.0f}, wi, n, SampledSpectrum(1.0f), true);
  EXPECT_TRUE(p.hero_only());
  for (int axis = 0; axis < 4; ++axis) {
    p.set_split_axis(axis);
    EXPECT_TRUE(p.hero_only());
    EXPECT_EQ(p.split_axis(), axis);
  }
  p.set_directions(n, wi);
  EXPECT_TRUE(p.hero_only());
  p.set_hero_only(false);
  EXPECT_FALSE(p.hero_only());
  EXPECT_EQ(p.split_axis(), 3);
  EXPECT_LE(angle_between(p.incoming(), n), kOctahedral15MaxError);
}

TEST(Photon, AxisDirectionsAreExact) {
  for (int a = 0; a < 3; ++a) {
    for (float s : {-1.0f, 1.0f}) {
      glm::vec3 d(0.0f);
      d[a] = s;
      EXPECT_EQ(decode_octahedral15(encode_octahedral15(d)), d);
      EXPECT_EQ(decode_octahedral15(encode_octahedral15(3.0f * d)), d);  // need not be unit
    }
  }
}

TEST(Photon, FieldsDoNotOverwriteEachOther) {
  test::TestRandom rng(12);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 wi = random_direction(rng), n = random_direction(rng);
    const SampledSpectrum power(std::array<float, 4>{1.0f, 2.0f, 3.0f, static_cast<float>(i)});
    Photon p = make_photon({1.0f, 2.0f, 3.0f}, wi, n, power);
    for (int axis = 3; axis >= 0; --axis) {
      p.set_split_axis(axis);
      EXPECT_EQ(p.split_axis(), axis);
      EXPECT_LE(angle_between(p.incoming(), wi), kOctahedral15MaxError);
      EXPECT_LE(angle_between(p.normal(), n), kOctahedral14MaxError);
    }
    p.set_directions(n, wi);  // swapped; the axis stays
    EXPECT_EQ(p.split_axis(), 0);
    EXPECT_LE(angle_between(p.incoming(), n), kOctahedral15MaxError);
    EXPECT_EQ(p.power_spectrum(), power);
    EXPECT_EQ(p.position, glm::vec3(1.0f, 2.0f, 3.0f));
  }
}

}  // namespace
}  // namespace candela
