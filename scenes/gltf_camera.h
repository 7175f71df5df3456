#pragma once
// glTF cameras as scene cameras.
//
// The glTF importer (scenes/gltf_loader.h) records every camera instance, a
// node of the imported scene with a "camera", as a GltfCamera: the camera's
// fields as the file gives them and the node's world transform (the scene
// file's placement included). Nothing is validated then: a camera that is
// never used cannot fail a load.
//
// A scene uses one of them:
//  * when the scene file has no "camera": the first camera instance of the
//    first glTF shape that has any (nodes depth-first from the default
//    scene's roots, children in order);
//  * "camera": "gltf": the same, but a scene without any glTF camera is an
//    error;
//  * "camera": {"gltf": 2 | "name", "file": "model.gltf", "resolution": [w, h]}:
//    cameras[2] of the file, or the camera with that name (a camera name
//    first, else the name of the node holding it; either must be unique);
//    "file" (optional) picks a glTF shape by its "file" as written, else the
//    first glTF shape that has cameras is searched.
//
// The conversion: the camera looks along the node's local -Z with its local +Y
// up (glTF 2.0, section Cameras); position = world * (0, 0, 0, 1), view
// direction = world * (0, 0, -1, 0), up = world * (0, 1, 0, 0). The glTF
// perspective yfov is the full vertical field of view in radians; the scene
// camera's fov is the full vertical field of view in degrees
// (integrators/camera.h: tan(fov / 2) at the top edge of the film), so
// fov = yfov * 180 / pi with nothing else changed. The resolution is the
// request's, else 512 pixels high and round(512 * aspectRatio) wide (512 x
// 512 without aspectRatio). znear and zfar are checked but not applied: the
// pinhole camera sees from its position on, with no clipping planes.
// Orthographic cameras are refused (the project has only the perspective
// pinhole camera).

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace candela {

struct CameraDescription;
struct SceneDescription;

struct GltfCamera {
  std::string origin;       // message prefix: scene file, shape key and glTF path ("scene.json: shapes[0].file: m.gltf")
  std::string file;         // the glTF file as the scene file wrote it
  std::string shape;        // the key path of its glTF shape in the scene file ("shapes[0]"; "" when loaded directly)
  int index = -1;           // in the file's "cameras"
  std::string name;         // the camera's name ("" when unnamed)
  int node = -1;            // the node holding it
  std::string node_name;
  std::string type;         // "perspective" or "orthographic" (tinygltf refuses any other)
  double yfov = 0.0;        // perspective, radians
  double aspect_ratio = 0.0;  // perspective; 0: not given
  double znear = 0.0;
  double zfar = 0.0;        // 0: not given (infinite, perspective only)
  double xmag = 0.0, ymag = 0.0;  // orthographic
  glm::dmat4 world{1.0};

  // "cameras[1] \"Main\" (on nodes[4] \"CameraNode\")" for messages.
  std::string label() const;
};

// What the scene file's "camera" asked for, when it names a glTF camera.
struct GltfCameraRequest {
  std::string key_path = "camera";
  std::variant<std::monostate, int, std::string> which;  // first camera, cameras[i], or by name
  std::string file;                                      // "" : any glTF shape
  std::optional<std::pair<int, int>> resolution;
};

// True when the "camera" value asks for a glTF camera: a string, or an object
// with a "gltf" key.
bool is_gltf_camera_request(const nlohmann::json& camera);
// Throws SceneError (file, key path, what was expected) for a malformed request.
GltfCameraRequest parse_gltf_camera_request(const nlohmann::json& camera, const std::string& key_path,
                                            const std::string& file);

// The scene camera for a glTF camera; warnings gets notes that change nothing
// (an aspectRatio or xmag / ymag differing from the resolution, a scaled or
// mirrored node). An orthographic camera's view is 2 ymag high (its width
// follows the resolution). Throws SceneError naming camera.origin, the camera
// and the field for yfov outside (0, pi) or not finite, aspectRatio < 0 or not
// finite, a perspective znear <= 0, an orthographic xmag or ymag not > 0 or
// znear < 0, zfar not above znear, a non-finite value, or a transform that
// collapses the view direction or the up vector.
CameraDescription gltf_camera_description(const GltfCamera& camera, const std::optional<std::pair<int, int>>& resolution,
                                          std::vector<std::string>& warnings);

// After the scene file's shapes are read: gives scene.camera from the glTF
// cameras per the rules above (request: the scene file's "camera" when it
// named a glTF camera; none when it had no "camera"), and states the choice
// in scene.defaults (candela.gltfCamera). Leaves a camera the scene file gave
// alone (with a warning when glTF cameras go unused). resolution, when set,
// replaces the camera's (the command line's --resolution, applied before the
// framing so that the image is what the user asked for).
void choose_gltf_camera(const std::optional<GltfCameraRequest>& request, SceneDescription& scene,
                        const std::optional<std::pair<int, int>>& resolution = std::nullopt);

}  // namespace candela
