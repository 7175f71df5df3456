// The scene camera made from a glTF camera projects points where glTF's own
// view and projection matrices put them (glTF 2.0, section Cameras:
// view = inverse(node world matrix), the perspective matrix of yfov and
// aspectRatio), and the default camera of a glTF rendered directly has the
// whole bounding box in view.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>
#include <numbers>
#include <random>

#include "integrators/camera.h"
#include "scenes/gltf_camera.h"
#include "scenes/gltf_default_scene.h"
#include "scenes/scene_description.h"

namespace candela {
namespace {

// glTF's projection of world point p to pixel coordinates (x right, y down from the top-left corner) on a W x H image.
bool gltf_project(const glm::dmat4& world, double yfov, double aspect, int width, int height, const glm::dvec3& p,
                  glm::dvec2& pixel) {
  const glm::dvec4 v = glm::inverse(world) * glm::dvec4(p, 1.0);
  if (!(v.z < 0.0)) return false;
  const double t = std::tan(0.5 * yfov);
  // The glTF perspective matrix: x' = x / (aspect t), y' = y / t, w' = -z.
  const double ndc_x = v.x / (aspect * t) / -v.z, ndc_y = v.y / t / -v.z;
  pixel = {(ndc_x + 1.0) * 0.5 * width, (1.0 - ndc_y) * 0.5 * height};
  return true;
}

// Random camera poses (rotation, translation, uniform scale), fields of view and aspect ratios: every visible test
// point lands on the same pixel position, to 1e-3 pixels, through Camera as through glTF's matrices.
TEST(GltfCameraProjection, MatchesGltfViewAndProjectionMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const glm::dquat q = glm::normalize(glm::dquat(u(rng), u(rng), u(rng), u(rng)));
    const glm::dvec3 t(5 * u(rng), 5 * u(rng), 5 * u(rng));
    const double scale = 1.5 + u(rng);
    GltfCamera g;
    g.origin = "test.gltf";
    g.index = 0;
    g.node = 0;
    g.type = "perspective";
    g.yfov = 0.1 + 1.4 * (u(rng) + 1.0);
    g.aspect_ratio = 0.5 + (u(rng) + 1.0);
    g.znear = 0.01;
    g.world = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), glm::dvec3(scale));
    std::vector<std::string> warnings;
    const CameraDescription d = gltf_camera_description(g, std::nullopt, warnings);
    EXPECT_TRUE(warnings.empty());
    const Camera camera(d.position, d.look_at, d.up, d.fov_deg, d.width, d.height);
    for (int k = 0; k < 20; ++k) {
      const glm::dvec3 p = t + glm::dvec3(4 * u(rng), 4 * u(rng), 4 * u(rng));
      glm::dvec2 expected;
      if (!gltf_project(g.world, g.yfov, static_cast<double>(d.width) / d.height, d.width, d.height, p, expected)) continue;
      if (std::abs(expected.x) > 4.0 * d.width || std::abs(expected.y) > 4.0 * d.height) continue;  // near the eye plane
      glm::vec2 film;
      ASSERT_TRUE(camera.project(glm::vec3(p), film));
      const double e = glm::length(glm::dvec2(film) - expected);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-3 * std::max(1.0, glm::length(expected) / 256.0)) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  std::cout << "[ figures  ] " << checked << " points: worst difference " << worst << " pixels\n";
}

// Random boxes and image shapes: every corner of the box projects inside the image of the default camera.
TEST(GltfCameraProjection, DefaultCameraHasTheWholeBoxInView) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 500; ++trial) {
    const glm::vec3 c(100 * u(rng), 100 * u(rng), 100 * u(rng));
    const glm::vec3 half(std::exp(3 * u(rng)), std::exp(3 * u(rng)), std::exp(3 * u(rng)));
    const int w = 1 + static_cast<int>(500 * (u(rng) + 1.0f)), h = 1 + static_cast<int>(500 * (u(rng) + 1.0f));
    const CameraDescription d = default_framing_camera(c - half, c + half, w, h);
    const Camera camera(d.position, d.look_at, d.up, d.fov_deg, d.width, d.height);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 corner(k & 1 ? c.x + half.x : c.x - half.x, k & 2 ? c.y + half.y : c.y - half.y,
                             k & 4 ? c.z + half.z : c.z - half.z);
      glm::vec2 film;
      ASSERT_TRUE(camera.project(corner, film)) << trial;
      // A corner may lie on the circle where the bounding sphere touches the view cone, and so project onto the
      // inscribed circle, which meets the image's edges: float rounding (1e-3 pixels) is allowed there.
      EXPECT_GE(film.x, -1e-3f) << trial;
      EXPECT_LE(film.x, static_cast<float>(w) + 1e-3f) << trial;
      EXPECT_GE(film.y, -1e-3f) << trial;
      EXPECT_LE(film.y, static_cast<float>(h) + 1e-3f) << trial;
    }
  }
}

}  // namespace
}  // namespace candela
