// A degenerate camera is rejected when the scene is read, naming the file and
// the key: the renderer's camera would reject it too, but cannot say where.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "scenes/scene_description.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

std::string error_of(const std::string& camera) {
  try {
    (void)parse_scene(R"({"camera": )" + camera + "}", "cam.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneCamera, DegenerateCamerasNameTheFileAndKey) {
  EXPECT_EQ(error_of(R"({"position": [1, 2, 3], "look_at": [1, 2, 3]})"),
            "cam.json: camera.look_at: expected a point other than camera.position (the view direction is zero), got "
            "[1,2,3]");
  // The default look_at is (0, 1, 0): a position there is degenerate too.
  EXPECT_EQ(error_of(R"({"position": [0, 1, 0]})").rfind("cam.json: camera.look_at: ", 0), 0u);
  for (const char* up : {"[0, 2, 0]", "[0, -1, 0]", "[0, 0, 0]", "[0, 1, 1e-9]"}) {
    SCOPED_TRACE(up);
    const std::string m = error_of(std::string(R"({"position": [0, 0, 0], "look_at": [0, 3, 0], "up": )") + up + "}");
    EXPECT_EQ(m.rfind("cam.json: camera.up: expected a direction neither zero nor parallel to the view direction", 0), 0u)
        << m;
  }
  EXPECT_EQ(error_of(R"({"fov": 0})"), "cam.json: camera.fov: expected a finite number in (0, 180], got 0");
  EXPECT_EQ(error_of(R"({"fov": -10})"), "cam.json: camera.fov: expected a finite number in (0, 180], got -10");
  EXPECT_EQ(error_of(R"({"fov": 180})"), "cam.json: camera.fov: expected a vertical field of view in (0, 180) degrees, got 180");
  EXPECT_EQ(error_of(R"({"position": [0, "NaN", 0]})"),
            "cam.json: camera.position[1]: expected a number in [-3.4e+38, 3.4e+38], got \"NaN\"");
  EXPECT_EQ(error_of(R"({"look_at": [0, 0, 1e39]})"),
            "cam.json: camera.look_at[2]: expected a finite number in [-3.4e+38, 3.4e+38], got 1e+39");
}

TEST(SceneCamera, SlightlyTiltedUpAndNarrowFieldsOfViewAreAccepted) {
  EXPECT_EQ(error_of(R"({"position": [0, 0, 0], "look_at": [0, 3, 0], "up": [0, 1, 1e-3]})"), "(no error)");
  EXPECT_EQ(error_of(R"({"fov": 0.01})"), "(no error)");
  EXPECT_EQ(error_of(R"({"fov": 179.9})"), "(no error)");
}

TEST(SceneCamera, OrthographicCamerasTakeAViewHeightInsteadOfAFieldOfView) {
  const SceneDescription d = parse_scene(
      R"({"camera": {"projection": "orthographic", "view_height": 2.5, "position": [0, 3, 0], "look_at": [0, 0, 0],
          "up": [0, 0, -1], "resolution": [40, 20]}})",
      "cam.json");
  ASSERT_TRUE(d.camera);
  EXPECT_TRUE(d.camera->orthographic);
  EXPECT_EQ(d.camera->view_height, 2.5f);
  EXPECT_EQ(d.camera->width, 40);
  EXPECT_FALSE(parse_scene(R"({"camera": {"projection": "perspective", "fov": 30}})", "cam.json").camera->orthographic);
  EXPECT_EQ(error_of(R"({"projection": "orthographic"})"),
            "cam.json: camera.view_height: expected the height of an orthographic view in metres (a number > 0)");
  EXPECT_EQ(error_of(R"({"projection": "orthographic", "view_height": 0})"),
            "cam.json: camera.view_height: expected a finite number in (0, 1e+30], got 0");
  EXPECT_EQ(error_of(R"({"projection": "orthographic", "view_height": -1})"),
            "cam.json: camera.view_height: expected a finite number in (0, 1e+30], got -1");
  EXPECT_EQ(error_of(R"({"projection": "orthographic", "view_height": 1e-50})"),
            "cam.json: camera.view_height: expected the height of an orthographic view in metres (a number > 1e-30), "
            "got 1e-50");
  EXPECT_EQ(error_of(R"({"projection": "orthographic", "view_height": 2, "fov": 30})"),
            "cam.json: camera.fov: expected no field of view: an orthographic camera takes \"view_height\" (m) "
            "instead, got 30");
  EXPECT_EQ(error_of(R"({"view_height": 2})"),
            "cam.json: camera.view_height: expected only for \"projection\": \"orthographic\" (a perspective camera "
            "takes \"fov\"), got 2");
  EXPECT_EQ(error_of(R"({"projection": "fisheye"})"),
            "cam.json: camera.projection: expected \"perspective\" or \"orthographic\", got \"fisheye\"");
}

TEST(SceneCamera, ClippingPlanesAreDistancesAlongTheView) {
  const SceneDescription d = parse_scene(R"({"camera": {"near": 0.5, "far": 12}})", "cam.json");
  EXPECT_EQ(d.camera->clip_near, 0.5f);
  EXPECT_EQ(d.camera->clip_far, 12.0f);
  const SceneDescription none = parse_scene(R"({"camera": {}})", "cam.json");
  EXPECT_EQ(none.camera->clip_near, 0.0f);
  EXPECT_EQ(none.camera->clip_far, std::numeric_limits<float>::infinity());
  EXPECT_EQ(error_of(R"({"near": -1})"), "cam.json: camera.near: expected a finite number in [0, 1e+30], got -1");
  EXPECT_EQ(error_of(R"({"far": 0})"), "cam.json: camera.far: expected a finite number in (0, 1e+30], got 0");
  EXPECT_EQ(error_of(R"({"near": 2, "far": 2})"),
            "cam.json: camera.far: expected a far clipping plane beyond near (2 m), got 2");
}

}  // namespace
}  // namespace candela
