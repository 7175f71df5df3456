#include "geometry/frame.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_support.h"

namespace candela {
namespace {

void expect_orthonormal(const Frame& f, float tol) {
  EXPECT_NEAR(glm::length(f.tangent), 1.0f, tol);
  EXPECT_NEAR(glm::length(f.bitangent), 1.0f, tol);
  EXPECT_NEAR(glm::length(f.normal), 1.0f, tol);
  EXPECT_NEAR(glm::dot(f.tangent, f.bitangent), 0.0f, tol);
  EXPECT_NEAR(glm::dot(f.tangent, f.normal), 0.0f, tol);
  EXPECT_NEAR(glm::dot(f.bitangent, f.normal), 0.0f, tol);
  // Right-handed.
  EXPECT_NEAR(glm::dot(glm::cross(f.tangent, f.bitangent), f.normal), 1.0f, tol);
}

TEST(geometry_Frame, DuffBasisIsOrthonormalForRandomAndSpecialNormals) {
  testing::Rng rng(1);
  for (int i = 0; i < 100000; ++i) {
    const Frame f = Frame::from_normal(rng.direction());
    const float err = std::abs(glm::dot(f.tangent, f.normal)) +
                      std::abs(glm::dot(f.bitangent, f.normal)) +
                      std::abs(glm::dot(f.tangent, f.bitangent)) +
                      std::abs(glm::length(f.tangent) - 1.0f) + std::abs(glm::length(f.bitangent) - 1.0f);
    ASSERT_LT(err, 2e-6f) << "normal " << f.normal.x << " " << f.normal.y << " " << f.normal.z;
  }
  // The directions that break other constructions: +-z, nearly -z, z = -0.
  const glm::vec3 specials[] = {{0, 0, 1},  {0, 0, -1}, {1, 0, -0.0f}, {1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, glm::normalize(glm::vec3(1e-4f, 2e-4f, -1.0f)),
                                glm::normalize(glm::vec3(-1e-7f, 1e-7f, -1.0f))};
  for (const glm::vec3& n : specials) {
    expect_orthonormal(Frame::from_normal(n), 1e-6f);
  }
}

TEST(geometry_Frame, LocalWorldRoundTrip) {
  testing::Rng rng(2);
  for (int i = 0; i < 1000; ++i) {
    const Frame f = Frame::from_normal(rng.direction());
    const glm::vec3 v = rng.direction() * 3.0f;
    const glm::vec3 back = f.to_world(f.to_local(v));
    EXPECT_NEAR(glm::length(back - v), 0.0f, 3e-6f);
    EXPECT_NEAR(f.to_local(f.normal).z, 1.0f, 1e-6f);
  }
}

TEST(geometry_Frame, TangentIsKeptWhenUsableAndReplacedWhenNot) {
  const glm::vec3 n(0, 0, 1);
  Frame f = Frame::from_normal_tangent(n, {2.0f, 0.0f, 0.5f});
  EXPECT_NEAR(f.tangent.x, 1.0f, 1e-7f);
  EXPECT_NEAR(f.tangent.z, 0.0f, 1e-7f);
  expect_orthonormal(f, 1e-6f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const glm::vec3 bad : {glm::vec3(0.0f), glm::vec3(0, 0, 3), glm::vec3(nan, 0, 0),
                              glm::vec3(std::numeric_limits<float>::infinity(), 0, 0)}) {
    f = Frame::from_normal_tangent(n, bad);
    expect_orthonormal(f, 1e-6f);
  }
}

TEST(geometry_Frame, DegenerateShadingNormalFallsBackToGeometric) {
  const glm::vec3 ng = glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const glm::vec3 bad : {glm::vec3(0.0f), glm::vec3(nan, 0, 1), glm::vec3(1e-30f, 0, 0),
                              glm::vec3(std::numeric_limits<float>::infinity(), 0, 0)}) {
    const Frame f = Frame::from_shading(bad, ng, {1, 0, 0});
    EXPECT_NEAR(glm::length(f.normal - ng), 0.0f, 1e-6f);
    expect_orthonormal(f, 1e-6f);
  }
  // A good but unnormalized shading normal is normalized, not replaced.
  const Frame f = Frame::from_shading({0, 0, 5}, ng, {1, 0, 0});
  EXPECT_EQ(f.normal, glm::vec3(0, 0, 1));
  // Everything bad: still a valid frame.
  expect_orthonormal(Frame::from_shading(glm::vec3(nan), glm::vec3(0.0f), glm::vec3(nan)), 1e-6f);
}

}  // namespace
}  // namespace candela
