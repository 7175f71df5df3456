#include "scenes/transform.h"

#include <gtest/gtest.h>

#include "scenes/scene_error.h"

namespace candela {
namespace {

glm::dmat4 parse(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  return parse_transform(JsonObject(j, "shapes[0].transform", "s.json"));
}

void expect_point(const glm::dmat4& m, glm::dvec3 p, glm::dvec3 expected) {
  const glm::dvec3 q = transform_point(m, p);
  EXPECT_NEAR(q.x, expected.x, 1e-6);
  EXPECT_NEAR(q.y, expected.y, 1e-6);
  EXPECT_NEAR(q.z, expected.z, 1e-6);
}

TEST(Transform, ScaleThenRotateXYZThenTranslate) {
  expect_point(parse(R"({})"), {1, 2, 3}, {1, 2, 3});
  expect_point(parse(R"({"translate": [1, 2, 3]})"), {1, 0, 0}, {2, 2, 3});
  expect_point(parse(R"({"scale": 2})"), {1, 2, 3}, {2, 4, 6});
  expect_point(parse(R"({"scale": [1, 2, 3]})"), {1, 1, 1}, {1, 2, 3});
  // Right-handed: +90 about Z takes +X to +Y.
  expect_point(parse(R"({"rotate": [0, 0, 90]})"), {1, 0, 0}, {0, 1, 0});
  // X first, then Y: Rx(90) takes +Y to +Z, then Ry(90) takes +Z to +X.
  // (Y first would leave +Y alone and then give +Z.)
  expect_point(parse(R"({"rotate": [90, 90, 0]})"), {0, 1, 0}, {1, 0, 0});
  // Scale before rotation before translation.
  expect_point(parse(R"({"translate": [0, 0, 5], "rotate": [0, 0, 90], "scale": [2, 1, 1]})"), {1, 0, 0}, {0, 2, 5});
}

TEST(Transform, NormalsUseTheInverseTranspose) {
  const glm::dmat4 m = compose_transform({0, 0, 0}, {0, 0, 0}, {1, 4, 1});
  const glm::dvec3 n = normal_matrix(m) * glm::dvec3(0, 1, 1);
  EXPECT_NEAR(n.y / n.z, 0.25, 1e-12);
}

TEST(Transform, ErrorsNameTheKey) {
  const auto message = [](const std::string& text) {
    try {
      parse(text);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message(R"({"scale": 0})").find("shapes[0].transform.scale: expected non-zero"), std::string::npos);
  EXPECT_NE(message(R"({"scale": [1, 2]})").find("shapes[0].transform.scale"), std::string::npos);
  EXPECT_NE(message(R"({"rotate": [1, 2]})").find("shapes[0].transform.rotate"), std::string::npos);
  EXPECT_NE(message(R"({"shift": [1, 2, 3]})").find("shapes[0].transform.shift"), std::string::npos);
}

}  // namespace
}  // namespace candela
