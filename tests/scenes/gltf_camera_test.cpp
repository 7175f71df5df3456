// glTF cameras as scene cameras (scenes/gltf_camera.h): what the importer
// records, how a scene file chooses one, the conversion of the pose, yfov
// and aspectRatio, and the errors for cameras Candela cannot use.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <numbers>

#include "scenes/gltf_camera_model.h"
#include "scenes/scene_file_test_support.h"

namespace candela {
namespace {

using test::GltfBuilder;
using test::ScratchDirectory;

constexpr double kPi = std::numbers::pi;

// A quad and two cameras: cameras[0] "Wide" on nodes "WideNode" (a child of a
// translated parent, rotated 90 degrees about +Y: at (3, 0.2, -0.1) looking
// along -X), cameras[1] "Tele" on "TeleNode" at (0, 0, 4) looking along -Z.
GltfBuilder two_camera_model() {
  GltfBuilder g;
  test::add_quad(g, {0, -0.5f, -0.5f}, {0, 0, 1}, {0, 1, 0}, test::add_grey_material(g, 0.5));
  const int wide = test::add_perspective_camera(g, 0.6, 1.5, "Wide");
  const int tele = test::add_perspective_camera(g, 0.2, 0.0, "Tele");
  const auto r = test::rotation_about_y(kPi / 2);
  const int child = g.add_node({{"name", "WideNode"}, {"camera", wide}, {"translation", {2.0, 0.2, -0.1}},
                                {"rotation", {r[0], r[1], r[2], r[3]}}},
                               false);
  g.add_node({{"name", "Parent"}, {"translation", {1.0, 0.0, 0.0}}, {"children", {child}}}, true);
  g.add_node({{"name", "TeleNode"}, {"camera", tele}, {"translation", {0.0, 0.0, 4.0}}}, true);
  return g;
}

glm::dvec3 view_direction(const CameraDescription& c) {
  return glm::normalize(glm::dvec3(c.look_at) - glm::dvec3(c.position));
}

std::string stated(const SceneDescription& d, const std::string& attribute) {
  for (const auto& s : d.defaults)
    if (s.attribute == attribute) return s.text;
  return "";
}

TEST(GltfCamera, SceneWithoutCameraUsesTheFirstGltfCamera) {
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", two_camera_model().gltf_text());
  const SceneDescription d = test::load(dir, test::gltf_scene("model.gltf"));
  ASSERT_EQ(d.gltf_cameras.size(), 2u);
  ASSERT_TRUE(d.camera.has_value());
  const CameraDescription& c = *d.camera;
  // The node hierarchy: parent (1, 0, 0) + child (2, 0.2, -0.1); -Z rotated 90 degrees about +Y is -X.
  EXPECT_NEAR(c.position.x, 3.0, 1e-6);
  EXPECT_NEAR(c.position.y, 0.2, 1e-6);
  EXPECT_NEAR(c.position.z, -0.1, 1e-6);
  const glm::dvec3 f = view_direction(c);
  EXPECT_NEAR(f.x, -1.0, 1e-6);
  EXPECT_NEAR(f.y, 0.0, 1e-6);
  EXPECT_NEAR(f.z, 0.0, 1e-6);
  EXPECT_NEAR(c.up.x, 0.0, 1e-6);
  EXPECT_NEAR(c.up.y, 1.0, 1e-6);
  EXPECT_NEAR(c.up.z, 0.0, 1e-6);
  // yfov (vertical, radians) is the scene camera's fov (vertical, degrees).
  EXPECT_FLOAT_EQ(c.fov_deg, static_cast<float>(0.6 * 180.0 / kPi));
  // 512 high, 512 * aspectRatio wide.
  EXPECT_EQ(c.width, 768);
  EXPECT_EQ(c.height, 512);
  const std::string text = stated(d, "candela.gltfCamera");
  EXPECT_NE(text.find("cameras[0] \"Wide\" (on nodes[1] \"WideNode\")"), std::string::npos) << text;
  EXPECT_NE(text.find("the scene gives no camera"), std::string::npos) << text;
  EXPECT_NE(text.find("cameras[1] \"Tele\""), std::string::npos) << text;  // the others are listed
}

// An orthographic glTF camera: a view 2 ymag high, 512 pixels high and 512 xmag / ymag wide unless a resolution is
// given (then the height is kept, with a warning when the ratio differs), stated with its size.
TEST(GltfCamera, OrthographicCameraGivesAViewTwoYmagHigh) {
  ScratchDirectory dir;
  GltfBuilder g;
  test::add_quad(g, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, test::add_grey_material(g, 0.5));
  g.doc["cameras"] = nlohmann::json::array({{{"type", "orthographic"}, {"name", "Plan"},
                                             {"orthographic", {{"xmag", 1.5}, {"ymag", 0.75}, {"znear", 0.0}, {"zfar", 9.0}}}}});
  g.add_node({{"name", "Holder"}, {"camera", 0}, {"translation", {0.5, 0.5, 3.0}}}, true);
  GltfBuilder::write(dir / "plan.gltf", g.gltf_text());
  const SceneDescription d = test::load(dir, test::gltf_scene("plan.gltf"));
  ASSERT_TRUE(d.camera.has_value());
  EXPECT_TRUE(d.camera->orthographic);
  EXPECT_FLOAT_EQ(d.camera->view_height, 1.5f);
  EXPECT_EQ(d.camera->width, 1024);
  EXPECT_EQ(d.camera->height, 512);
  EXPECT_NEAR(d.camera->position.z, 3.0, 1e-6);
  EXPECT_NEAR(view_direction(*d.camera).z, -1.0, 1e-6);
  const std::string text = stated(d, "candela.gltfCamera");
  EXPECT_NE(text.find("orthographic, a view 2 ymag = 1.5 m high, clipped to 0 .. 9 m along the view (znear, zfar), "
                      "1024x512 (512 high, the width from xmag / ymag 2)"),
            std::string::npos)
      << text;
  // znear and zfar are its clipping planes.
  EXPECT_EQ(d.camera->clip_near, 0.0f);
  EXPECT_EQ(d.camera->clip_far, 9.0f);
  const SceneDescription sized = test::load(dir, R"({"camera": {"gltf": "Plan", "resolution": [64, 64]},
    "shapes": [{"type": "gltf", "file": "plan.gltf"}]})");
  EXPECT_EQ(sized.camera->width, 64);
  EXPECT_FLOAT_EQ(sized.camera->view_height, 1.5f);
  EXPECT_TRUE(test::contains(sized.warnings, "orthographic.xmag / ymag 2 differs from the resolution 64x64")) << sized.warnings.size();
}

TEST(GltfCamera, SceneChoosesByIndexOrByCameraOrNodeName) {
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", two_camera_model().gltf_text());
  const auto with_camera = [](const std::string& camera) {
    return R"({"camera": )" + camera + R"(, "shapes": [{"type": "gltf", "file": "model.gltf"}]})";
  };
  for (const std::string camera : {R"({"gltf": 1})", R"({"gltf": "Tele"})", R"({"gltf": "TeleNode", "file": "model.gltf"})"}) {
    const SceneDescription d = test::load(dir, with_camera(camera));
    ASSERT_TRUE(d.camera.has_value()) << camera;
    EXPECT_NEAR(d.camera->position.z, 4.0, 1e-6) << camera;
    EXPECT_NEAR(view_direction(*d.camera).z, -1.0, 1e-6) << camera;
    EXPECT_FLOAT_EQ(d.camera->fov_deg, static_cast<float>(0.2 * 180.0 / kPi)) << camera;
    EXPECT_EQ(d.camera->width, 512) << camera;  // no aspectRatio: square
    EXPECT_EQ(d.camera->height, 512) << camera;
    // The perspective camera's znear is its near clipping plane; without zfar there is no far one.
    EXPECT_FLOAT_EQ(d.camera->clip_near, 0.01f) << camera;  // add_perspective_camera's znear
    EXPECT_EQ(d.camera->clip_far, std::numeric_limits<float>::infinity()) << camera;
  }
  const SceneDescription first = test::load(dir, with_camera(R"("gltf")"));
  EXPECT_NEAR(first.camera->position.x, 3.0, 1e-6);
  // A resolution of the request's own; one differing from aspectRatio keeps yfov, with a warning.
  const SceneDescription sized = test::load(dir, with_camera(R"({"gltf": 0, "resolution": [64, 64]})"));
  EXPECT_EQ(sized.camera->width, 64);
  EXPECT_EQ(sized.camera->height, 64);
  EXPECT_FLOAT_EQ(sized.camera->fov_deg, static_cast<float>(0.6 * 180.0 / kPi));
  EXPECT_TRUE(test::contains(sized.warnings, "aspectRatio 1.5 differs from the resolution 64x64")) << sized.warnings.size();
  // The scene file's own camera wins, and unused glTF cameras are said to be unused.
  const SceneDescription own = test::load(dir, with_camera(R"({"position": [0, 0, 9], "look_at": [0, 0, 0]})"));
  EXPECT_NEAR(own.camera->position.z, 9.0, 1e-6);
  EXPECT_TRUE(test::contains(own.warnings, "the scene file's own camera is used"));
  EXPECT_TRUE(own.defaults.empty());
}

TEST(GltfCamera, BadRequestsNameTheKeyAndListTheCameras) {
  ScratchDirectory dir;
  GltfBuilder::write(dir / "model.gltf", two_camera_model().gltf_text());
  const auto error = [&](const std::string& camera) {
    return test::error_of(dir, R"({"camera": )" + camera + R"(, "shapes": [{"type": "gltf", "file": "model.gltf"}]})");
  };
  const std::string scene = (dir / "scene.json").string();
  const std::string index = error(R"({"gltf": 5})");
  EXPECT_NE(index.find(scene + ": camera.gltf: expected the index of a camera"), std::string::npos) << index;
  EXPECT_NE(index.find("cameras[0] \"Wide\""), std::string::npos) << index;
  EXPECT_NE(index.find("cameras[1] \"Tele\""), std::string::npos) << index;
  const std::string name = error(R"({"gltf": "Zoom"})");
  EXPECT_NE(name.find("camera.gltf: expected the name of a camera"), std::string::npos) << name;
  EXPECT_NE(error(R"("sideways")").find("camera: expected an object, \"gltf\""), std::string::npos);
  EXPECT_NE(error(R"({"gltf": -1})").find("camera.gltf"), std::string::npos);
  EXPECT_NE(error(R"({"gltf": 0, "fov": 30})").find("camera.fov"), std::string::npos);
  EXPECT_NE(error(R"({"gltf": 0, "file": "other.gltf"})").find("camera.file"), std::string::npos);
  // "gltf" with no glTF camera at all.
  GltfBuilder plain;
  test::add_quad(plain, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, test::add_grey_material(plain, 0.5));
  GltfBuilder::write(dir / "plain.gltf", plain.gltf_text());
  const std::string none =
      test::error_of(dir, R"({"camera": "gltf", "shapes": [{"type": "gltf", "file": "plain.gltf"}]})");
  EXPECT_NE(none.find(scene + ": camera: expected a glTF camera"), std::string::npos) << none;
  // Without a "camera" and without glTF cameras the scene simply has none (measurement-only scenes).
  EXPECT_FALSE(test::load(dir, test::gltf_scene("plain.gltf")).camera.has_value());
}

// A camera Candela cannot use is an error naming the scene file, the glTF file,
// the camera (index and name) and the field, when the scene uses it.
TEST(GltfCamera, InvalidCamerasAreErrorsNamingFileAndCamera) {
  ScratchDirectory dir;
  struct Case {
    const char* what;
    nlohmann::json camera;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"zero yfov", {{"type", "perspective"}, {"perspective", {{"yfov", 0.0}, {"znear", 0.1}}}}, "perspective.yfov: expected a vertical field of view in (0, pi) radians, got 0"},
      {"negative yfov", {{"type", "perspective"}, {"perspective", {{"yfov", -0.5}, {"znear", 0.1}}}}, "perspective.yfov"},
      {"yfov of pi", {{"type", "perspective"}, {"perspective", {{"yfov", 3.2}, {"znear", 0.1}}}}, "perspective.yfov"},
      {"negative aspect", {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"aspectRatio", -2.0}}}}, "perspective.aspectRatio"},
      {"zero znear", {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.0}}}}, "perspective.znear"},
      {"zfar below znear", {{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 1.0}, {"zfar", 0.5}}}}, "perspective.zfar"},
      {"zero ymag", {{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 0.0}, {"znear", 0.1}, {"zfar", 10.0}}}}, "orthographic.ymag: expected half the view's height, a length > 0, got 0"},
      {"negative xmag", {{"type", "orthographic"}, {"orthographic", {{"xmag", -1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}}, "orthographic.xmag: expected half the view's width, a length > 0, got -1"},
      {"negative znear", {{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", -0.5}, {"zfar", 10.0}}}}, "orthographic.znear: expected a near-plane distance >= 0, got -0.5"},
      {"orthographic zfar below znear", {{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 2.0}, {"zfar", 1.0}}}}, "orthographic.zfar: expected a far-plane distance above znear (2), got 1"},
  };
  for (const auto& k : cases) {
    GltfBuilder g;
    test::add_quad(g, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, test::add_grey_material(g, 0.5));
    nlohmann::json cam = k.camera;
    cam["name"] = "Bad";
    g.doc["cameras"] = nlohmann::json::array({cam});
    g.add_node({{"name", "Holder"}, {"camera", 0}, {"translation", {0, 0, 3}}}, true);
    GltfBuilder::write(dir / "bad.gltf", g.gltf_text());
    const std::string m = test::error_of(dir, test::gltf_scene("bad.gltf"));
    EXPECT_NE(m.find((dir / "scene.json").string() + ": shapes[0].file: " + (dir / "bad.gltf").string() +
                     ": cameras[0] \"Bad\" (on nodes[1] \"Holder\")"),
              std::string::npos)
        << k.what << ": " << m;
    EXPECT_NE(m.find(k.expected), std::string::npos) << k.what << ": " << m;
    // Unused (the scene has its own camera), the same camera fails nothing.
    EXPECT_NO_THROW(test::load(dir, R"({"camera": {"position": [0, 0, 5]}, "shapes": [{"type": "gltf", "file": "bad.gltf"}]})"))
        << k.what;
    // A measurement scene (probes, no camera) keeps working, with the error as a warning.
    const SceneDescription probes = test::load(dir, R"({"shapes": [{"type": "gltf", "file": "bad.gltf"}],
      "probes": [{"name": "p", "type": "illuminance", "position": [0, 0, 1], "normal": [0, 0, 1]}]})");
    EXPECT_FALSE(probes.camera.has_value()) << k.what;
    EXPECT_TRUE(test::contains(probes.warnings, k.expected)) << k.what;
  }
}

// JSON holds no NaN (and tinygltf refuses numbers beyond a double), so a non-finite field reaches the camera only
// from code; it is refused all the same.
TEST(GltfCamera, NonFiniteFieldsAreErrors) {
  GltfCamera c;
  c.origin = "m.gltf";
  c.index = 2;
  c.name = "N";
  c.node = 5;
  c.type = "perspective";
  c.yfov = std::nan("");
  c.znear = 0.1;
  std::vector<std::string> warnings;
  try {
    gltf_camera_description(c, std::nullopt, warnings);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "m.gltf: cameras[2] \"N\" (on nodes[5]): perspective.yfov: expected a vertical field "
                                     "of view in (0, pi) radians, got nan");
  }
  c.yfov = 0.5;
  c.aspect_ratio = std::numeric_limits<double>::infinity();
  EXPECT_THROW(gltf_camera_description(c, std::nullopt, warnings), SceneError);
  c.aspect_ratio = 0.0;
  c.world[3][0] = std::nan("");
  EXPECT_THROW(gltf_camera_description(c, std::nullopt, warnings), SceneError);
}

TEST(GltfCamera, CollapsedTransformIsAnErrorAndAMirroredOneAWarning) {
  ScratchDirectory dir;
  const auto model = [](nlohmann::json node) {
    GltfBuilder g;
    test::add_quad(g, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, test::add_grey_material(g, 0.5));
    node["camera"] = test::add_perspective_camera(g, 0.5, 0.0, "C");
    g.add_node(node, true);
    return g.gltf_text();
  };
  GltfBuilder::write(dir / "flat.gltf", model({{"translation", {0, 0, 3}}, {"scale", {1.0, 1.0, 0.0}}}));
  const std::string m = test::error_of(dir, test::gltf_scene("flat.gltf"));
  EXPECT_NE(m.find("cameras[0] \"C\" (on nodes[1]): nodes[1]: its world transform collapses"), std::string::npos) << m;
  GltfBuilder::write(dir / "mirror.gltf", model({{"translation", {0, 0, 3}}, {"scale", {-1.0, 2.0, 1.0}}}));
  const SceneDescription d = test::load(dir, test::gltf_scene("mirror.gltf"));
  EXPECT_TRUE(test::contains(d.warnings, "scales unevenly, shears or mirrors"));
  EXPECT_NEAR(view_direction(*d.camera).z, -1.0, 1e-6);
  EXPECT_NEAR(d.camera->up.y, 1.0, 1e-6);  // normalised: the scale of 2 changes nothing
}

}  // namespace
}  // namespace candela
