#include "scenes/gltf_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "scenes/json_reader.h"
#include "scenes/scene_description.h"
#include "scenes/scene_error.h"
#include "scenes/transform.h"

namespace candela {
namespace {

constexpr int kDefaultHeight = 512;

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string vector_text(const glm::dvec3& v) {
  return "(" + number_text(v.x) + ", " + number_text(v.y) + ", " + number_text(v.z) + ")";
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// The resolution a camera gets and the reason, for the stated choice.
std::pair<int, int> resolution_for(const GltfCamera& c, const std::optional<std::pair<int, int>>& given, std::string* why) {
  if (given) {
    if (why) *why = "as given";
    return *given;
  }
  if (c.type == "orthographic") {
    const double ratio = c.xmag / c.ymag;
    const double w = std::round(kDefaultHeight * ratio);
    if (why) *why = "512 high, the width from xmag / ymag " + number_text(ratio);
    return {static_cast<int>(std::clamp(w, 1.0, 65536.0)), kDefaultHeight};
  }
  if (c.aspect_ratio > 0.0) {
    const double w = std::round(kDefaultHeight * c.aspect_ratio);
    if (why) *why = "512 high, the width from aspectRatio " + number_text(c.aspect_ratio);
    return {static_cast<int>(std::clamp(w, 1.0, 65536.0)), kDefaultHeight};
  }
  if (why) *why = "512 x 512: the camera has no aspectRatio";
  return {kDefaultHeight, kDefaultHeight};
}

}  // namespace

std::string GltfCamera::label() const {
  std::string s = "cameras[" + std::to_string(index) + "]";
  if (!name.empty()) s += " " + quoted(name);
  s += " (on nodes[" + std::to_string(node) + "]";
  if (!node_name.empty()) s += " " + quoted(node_name);
  return s + ")";
}

bool is_gltf_camera_request(const nlohmann::json& camera) {
  return camera.is_string() || (camera.is_object() && camera.contains("gltf"));
}

GltfCameraRequest parse_gltf_camera_request(const nlohmann::json& camera, const std::string& key_path,
                                            const std::string& file) {
  GltfCameraRequest r;
  r.key_path = key_path;
  if (camera.is_string()) {
    if (camera.get<std::string>() != "gltf")
      throw SceneError(file + ": " + key_path + ": expected an object, \"gltf\" or {\"gltf\": index or name}, got \"" +
                       camera.get<std::string>() + "\"");
    return r;
  }
  JsonObject o(camera, key_path, file);
  const nlohmann::json& which = o.raw("gltf");
  if (which.is_number_integer() || which.is_number_unsigned()) {
    const auto i = which.get<long long>();
    if (i < 0 || i > 1000000000) o.fail("gltf", "the index of a glTF camera (an integer >= 0) or its name");
    r.which = static_cast<int>(i);
  } else if (which.is_string() && !which.get<std::string>().empty()) {
    r.which = which.get<std::string>();
  } else {
    o.fail("gltf", "the index of a glTF camera (an integer >= 0) or its name");
  }
  r.file = o.string_or("file", "");
  if (o.has("resolution")) {
    const auto v = o.numbers("resolution", {1.0, 65536.0});
    if (v.size() != 2 || v[0] != static_cast<int>(v[0]) || v[1] != static_cast<int>(v[1]))
      o.fail("resolution", "[width, height], two integers in [1, 65536]");
    r.resolution = std::pair<int, int>(static_cast<int>(v[0]), static_cast<int>(v[1]));
  }
  o.finish();
  return r;
}

CameraDescription gltf_camera_description(const GltfCamera& c, const std::optional<std::pair<int, int>>& resolution,
                                          std::vector<std::string>& warnings) {
  const std::string where = c.origin + ": " + c.label();
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw SceneError(where + (field.empty() ? "" : ": " + field) + ": " + what);
  };
  const bool orthographic = c.type == "orthographic";
  if (!orthographic && c.type != "perspective") fail("type", "expected perspective or orthographic, got " + quoted(c.type));
  float fov_deg = 0.0f;
  if (orthographic) {
    // xmag and ymag are half the view's width and height in the camera's units (metres here).
    if (!(std::isfinite(c.ymag) && c.ymag > 0.0 && c.ymag < 1e30))
      fail("orthographic.ymag", "expected half the view's height, a length > 0, got " + number_text(c.ymag));
    if (!(std::isfinite(c.xmag) && c.xmag > 0.0 && c.xmag < 1e30))
      fail("orthographic.xmag", "expected half the view's width, a length > 0, got " + number_text(c.xmag));
    if (!(std::isfinite(c.znear) && c.znear >= 0.0))
      fail("orthographic.znear", "expected a near-plane distance >= 0, got " + number_text(c.znear));
    if (!(std::isfinite(c.zfar) && c.zfar > c.znear))
      fail("orthographic.zfar", "expected a far-plane distance above znear (" + number_text(c.znear) + "), got " +
                                    number_text(c.zfar));
  } else {
    if (!(std::isfinite(c.yfov) && c.yfov > 0.0 && c.yfov < std::numbers::pi))
      fail("perspective.yfov", "expected a vertical field of view in (0, pi) radians, got " + number_text(c.yfov));
    fov_deg = static_cast<float>(c.yfov * 180.0 / std::numbers::pi);
    if (!(fov_deg < 180.0f && fov_deg > 0.0f))
      fail("perspective.yfov", "expected a vertical field of view in (0, pi) radians, got " + number_text(c.yfov) +
                                   " (180 degrees in single precision)");
    if (!(std::isfinite(c.aspect_ratio) && c.aspect_ratio >= 0.0))
      fail("perspective.aspectRatio", "expected a width / height ratio > 0, got " + number_text(c.aspect_ratio));
    if (!(std::isfinite(c.znear) && c.znear > 0.0))
      fail("perspective.znear", "expected a near-plane distance > 0, got " + number_text(c.znear));
    if (c.zfar != 0.0 && !(std::isfinite(c.zfar) && c.zfar > c.znear))
      fail("perspective.zfar", "expected a far-plane distance above znear (" + number_text(c.znear) + "), got " +
                                   number_text(c.zfar));
  }
  // The pose: -Z is the view direction, +Y up, of the node's world transform.
  const glm::dvec3 position = transform_point(c.world, glm::dvec3(0.0));
  const glm::dvec3 forward = transform_direction(c.world, glm::dvec3(0.0, 0.0, -1.0));
  const glm::dvec3 up = transform_direction(c.world, glm::dvec3(0.0, 1.0, 0.0));
  const double lf = glm::length(forward), lu = glm::length(up);
  const std::string node = "nodes[" + std::to_string(c.node) + "]";
  if (!(std::isfinite(glm::length(position)) && std::isfinite(lf) && std::isfinite(lu)))
    fail(node, "its world transform is not finite");
  if (!(lf > 0.0) || !(lu > 0.0) ||
      !(glm::length(glm::cross(forward / lf, up / lu)) > 1e-6))
    fail(node, "its world transform collapses the camera's view direction (-Z) or up (+Y), or makes them parallel");
  const glm::dmat3 m(c.world);
  const double l0 = glm::length(m[0]), l1 = glm::length(m[1]), l2 = glm::length(m[2]);
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(a, b); };
  const bool even = near(l0, l1) && near(l1, l2) && std::abs(glm::dot(m[0], m[1])) <= 1e-6 * l0 * l1 &&
                    std::abs(glm::dot(m[1], m[2])) <= 1e-6 * l1 * l2 && std::abs(glm::dot(m[0], m[2])) <= 1e-6 * l0 * l2;
  if (!even || glm::determinant(m) < 0.0)
    warnings.push_back(where + ": " + node +
                       ": its world transform scales unevenly, shears or mirrors; only the camera's position, view "
                       "direction (-Z) and up (+Y) are taken from it, so the image is neither distorted nor mirrored");
  CameraDescription d;
  d.position = glm::vec3(position);
  // The look-at point at a distance of the position's own magnitude (at least 1), so that float rounding of the two
  // points changes the view direction by about float epsilon only.
  d.look_at = glm::vec3(position + forward / lf * std::max(1.0, glm::length(position)));
  d.up = glm::vec3(up / lu);
  std::tie(d.width, d.height) = resolution_for(c, resolution, nullptr);
  // znear and zfar are the camera's clipping planes (zfar 0: none, perspective only).
  d.clip_near = static_cast<float>(c.znear);
  d.clip_far = c.zfar > 0.0 ? static_cast<float>(c.zfar) : std::numeric_limits<float>::infinity();
  if (!std::isfinite(d.clip_near))
    fail(orthographic ? "orthographic.znear" : "perspective.znear",
         "expected a near-plane distance single precision can hold, got " + number_text(c.znear));
  if (!(d.clip_far > d.clip_near))  // apart in double, equal in float
    fail(orthographic ? "orthographic.zfar" : "perspective.zfar",
         "expected a far-plane distance above znear (" + number_text(c.znear) + ") in single precision, got " +
             number_text(c.zfar));
  const double aspect = static_cast<double>(d.width) / d.height;
  if (orthographic) {
    d.orthographic = true;
    d.view_height = static_cast<float>(2.0 * c.ymag);
    if (resolution && std::abs(aspect - c.xmag / c.ymag) > 1e-3 * (c.xmag / c.ymag))
      warnings.push_back(where + ": orthographic.xmag / ymag " + number_text(c.xmag / c.ymag) +
                         " differs from the resolution " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                         " (" + number_text(aspect) + "); the view's height 2 ymag is kept and its width follows the "
                         "resolution");
  } else {
    d.fov_deg = fov_deg;
    if (resolution && c.aspect_ratio > 0.0 && std::abs(aspect - c.aspect_ratio) > 1e-3 * c.aspect_ratio)
      warnings.push_back(where + ": perspective.aspectRatio " + number_text(c.aspect_ratio) +
                         " differs from the resolution " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                         " (" + number_text(aspect) + "); the vertical field of view yfov is kept and the width follows "
                         "the resolution");
  }
  return d;
}

void choose_gltf_camera(const std::optional<GltfCameraRequest>& request, SceneDescription& scene,
                        const std::optional<std::pair<int, int>>& resolution) {
  const auto& cameras = scene.gltf_cameras;
  if (scene.camera) {
    if (!cameras.empty())
      scene.warnings.push_back(scene.file + ": camera: the scene file's own camera is used; the " +
                               std::to_string(cameras.size()) + " glTF camera instance(s) (the first: " +
                               cameras.front().origin + ": " + cameras.front().label() + ") are not");
    return;
  }
  if (!request && cameras.empty()) return;
  const std::string key = request ? scene.file + ": " + request->key_path : "";
  if (cameras.empty())
    throw SceneError(key + ": expected a glTF camera, but no glTF shape of the scene has a camera on a node of its "
                           "default scene");
  // The glTF shape to take the camera from.
  std::string shape = cameras.front().shape;
  if (request && !request->file.empty()) {
    const auto it = std::find_if(cameras.begin(), cameras.end(), [&](const GltfCamera& c) { return c.file == request->file; });
    if (it == cameras.end())
      throw SceneError(key + ".file: expected the \"file\" of a glTF shape that has cameras, got \"" + request->file + "\"");
    shape = it->shape;
  }
  std::vector<const GltfCamera*> candidates;
  for (const auto& c : cameras)
    if (c.shape == shape) candidates.push_back(&c);
  const auto available = [&] {
    std::string s;
    for (const auto* c : candidates) s += (s.empty() ? "" : ", ") + c->label();
    return candidates.front()->file + " has " + s;
  };
  const GltfCamera* chosen = candidates.front();
  if (request && std::holds_alternative<int>(request->which)) {
    const int i = std::get<int>(request->which);
    const auto it = std::find_if(candidates.begin(), candidates.end(), [&](const GltfCamera* c) { return c->index == i; });
    if (it == candidates.end())
      throw SceneError(key + ".gltf: expected the index of a camera on a node of the glTF's default scene, got " +
                       std::to_string(i) + " (" + available() + ")");
    chosen = *it;
  } else if (request && std::holds_alternative<std::string>(request->which)) {
    const std::string& name = std::get<std::string>(request->which);
    // A camera's own name first, then the name of the node holding it; each must pick one camera (node).
    std::set<int> by_camera, by_node;
    for (const auto* c : candidates) {
      if (c->name == name) by_camera.insert(c->index);
      if (c->node_name == name) by_node.insert(c->node);
    }
    if (by_camera.size() > 1 || (by_camera.empty() && by_node.size() > 1))
      throw SceneError(key + ".gltf: the name \"" + name + "\" is ambiguous (" + available() + "); give the index");
    if (by_camera.empty() && by_node.empty())
      throw SceneError(key + ".gltf: expected the name of a camera (or of a node holding one), got \"" + name + "\" (" +
                       available() + ")");
    for (const auto* c : candidates)
      if (by_camera.empty() ? c->node == *by_node.begin() : c->index == *by_camera.begin()) {
        chosen = c;
        break;
      }
  }
  const std::optional<std::pair<int, int>> size = resolution ? resolution : request ? request->resolution : std::nullopt;
  std::vector<std::string> notes;
  try {
    scene.camera = gltf_camera_description(*chosen, size, notes);
  } catch (const SceneError& e) {
    // A scene with probes and no "camera" may be for measurements only: a camera it never asked for does not fail it.
    if (request || scene.probes.empty()) throw;
    scene.warnings.push_back(std::string(e.what()) + " (so the scene has no camera; it can be measured, not rendered)");
    return;
  }
  for (auto& n : notes) scene.warnings.push_back(std::move(n));
  std::string why;
  resolution_for(*chosen, size, &why);
  const CameraDescription& d = *scene.camera;
  const glm::dvec3 forward = glm::normalize(glm::dvec3(d.look_at) - glm::dvec3(d.position));
  std::string text = "camera from " + chosen->file + " " + chosen->label() + ": position " +
                     vector_text(glm::dvec3(d.position)) + ", looking along " + vector_text(forward) + ", up " +
                     vector_text(glm::dvec3(d.up)) +
                     (d.orthographic ? ", orthographic, a view 2 ymag = " + number_text(d.view_height) + " m high"
                                     : ", vertical field of view yfov " + number_text(chosen->yfov) + " rad = " +
                                           number_text(d.fov_deg) + " degrees") +
                     ", clipped to " + number_text(d.clip_near) + " .. " +
                     (std::isfinite(d.clip_far) ? number_text(d.clip_far) : std::string("infinity")) +
                     " m along the view (znear, zfar), " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                     " (" + why + ")";
  if (!request) text += "; the scene gives no camera, so the first glTF camera is used";
  if (candidates.size() > 1)
    text += "; " + available() + " (choose with \"camera\": {\"gltf\": index or name} in a scene file)";
  scene.defaults.push_back({"candela.gltfCamera", text});
}

}  // namespace candela
