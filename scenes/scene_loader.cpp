#include "scenes/scene_loader.h"

#include <filesystem>
#include <glm/geometric.hpp>
#include <fstream>
#include <numbers>
#include <sstream>

#include "lights/cie_overcast_sky.h"
#include "lights/eulumdat_file.h"
#include "lights/goniometric_light.h"
#include "lights/ies_file.h"
#include "lights/spot_light.h"
#include "photometry/photometry.h"
#include "scenes/gltf_camera.h"
#include "scenes/gltf_loader.h"
#include "scenes/json_reader.h"
#include "scenes/json_document.h"
#include "scenes/material_parser.h"
#include "scenes/probe_parser.h"
#include "scenes/spectrum_parser.h"
#include "scenes/transform.h"
#include "spectral/cie_illuminants.h"
#include "spectral/spectral_integration.h"
#include "spectral/wavelength_distribution.h"
#include "spectral/wavelength_range.h"

namespace candela {
namespace {

CameraDescription parse_camera(JsonObject o) {
  CameraDescription c;
  c.position = o.vec3_or("position", c.position);
  c.look_at = o.vec3_or("look_at", c.look_at);
  c.up = o.vec3_or("up", c.up);
  const std::string projection = o.string_or("projection", "perspective");
  if (projection != "perspective" && projection != "orthographic")
    o.fail("projection", "\"perspective\" or \"orthographic\"");
  c.orthographic = projection == "orthographic";
  if (c.orthographic) {
    if (o.has("fov")) o.fail("fov", "no field of view: an orthographic camera takes \"view_height\" (m) instead");
    if (!o.has("view_height")) o.fail("view_height", "the height of an orthographic view in metres (a number > 0)");
    c.view_height = static_cast<float>(o.number_or("view_height", 0.0, {0.0, 1e30, true}));
    if (!(c.view_height > 0.0f))  // positive in double, zero in float
      o.fail("view_height", "the height of an orthographic view in metres (a number > 1e-30)");
  } else {
    if (o.has("view_height"))
      o.fail("view_height", "only for \"projection\": \"orthographic\" (a perspective camera takes \"fov\")");
    c.fov_deg = static_cast<float>(o.number_or("fov", c.fov_deg, {0.0, 180.0, true}));
    if (c.fov_deg >= 180.0f) o.fail("fov", "a vertical field of view in (0, 180) degrees");
  }
  // The same degeneracies Camera rejects, here where the key can be named.
  const glm::vec3 view = c.look_at - c.position;
  if (!(glm::length(view) > 0.0f)) o.fail("look_at", "a point other than camera.position (the view direction is zero)");
  if (!(glm::length(glm::cross(glm::normalize(view), c.up)) > 1e-6f * glm::length(c.up)))
    o.fail("up", "a direction neither zero nor parallel to the view direction (look_at - position)");
  c.clip_near = static_cast<float>(o.number_or("near", 0.0, {0.0, 1e30}));
  if (o.has("far")) {
    c.clip_far = static_cast<float>(o.number("far", {0.0, 1e30, true}));
    if (!(c.clip_far > c.clip_near)) {
      std::ostringstream near;
      near << c.clip_near;
      o.fail("far", "a far clipping plane beyond near (" + near.str() + " m)");
    }
  }
  if (o.has("resolution")) {
    const auto r = o.numbers("resolution", {1.0, 65536.0});
    if (r.size() != 2 || r[0] != static_cast<int>(r[0]) || r[1] != static_cast<int>(r[1]))
      o.fail("resolution", "[width, height], two integers in [1, 65536]");
    c.width = static_cast<int>(r[0]), c.height = static_cast<int>(r[1]);
  } else {
    o.optional_raw("resolution");
  }
  o.finish();
  return c;
}

RenderSettings parse_render(JsonObject o) {
  RenderSettings r;
  r.spp = o.integer_or("spp", r.spp, 1, 1 << 24);
  r.max_depth = o.integer_or("max_depth", r.max_depth, 1, 1000000);
  r.seed = static_cast<std::uint64_t>(o.integer_or("seed", 0, 0, 2147483647));
  r.roulette_threshold = o.optional_number("roulette_threshold", {0.0, 1.0, true});
  r.integrator = o.string_or("integrator", r.integrator);
  if (r.integrator != "auto" && r.integrator != "path" && r.integrator != "photon" && r.integrator != "sppm")
    o.fail("integrator", "path, photon, sppm or auto");
  const std::string wavelengths = o.string_or("wavelengths", to_string(r.wavelengths));
  if (wavelengths != "adaptive" && wavelengths != "visible" && wavelengths != "uniform")
    o.fail("wavelengths", "adaptive, visible or uniform");
  r.wavelengths = parse_wavelength_strategy(wavelengths, "render.wavelengths");
  r.sampler = o.string_or("sampler", r.sampler);
  if (r.sampler != "owen-sobol" && r.sampler != "independent-lattice") o.fail("sampler", "owen-sobol or independent-lattice");
  o.finish();
  return r;
}


double integrate_over_range(const Spectrum& s) { return integrate(s, kLambdaMin, kLambdaMax); }

// The spectrum shape and the absolute scale of an emitter or light.
// quantities: {photometric key, radiometric key} pairs; the divisor turns the
// value given into the one per unit of what the spectrum is a density of.
Spectrum absolute_spectrum(JsonObject& o, const Spectrum& shape,
                           const std::vector<std::pair<std::string, double>>& keys_and_divisors) {
  std::vector<std::string> keys;
  for (const auto& [k, d] : keys_and_divisors) keys.push_back(k);
  const std::string key = o.one_of(keys, true);
  double divisor = 1.0;
  for (const auto& [k, d] : keys_and_divisors)
    if (k == key) divisor = d;
  const double value = o.number(key, NumberRange::non_negative()) / divisor;
  const bool radiometric = key == "radiance" || key == "radiant_intensity" || key == "power" || key == "irradiance";
  try {
    if (radiometric) {
      // The spectrum integrated over the transported range equals the radiometric value.
      const double unit = integrate_over_range(shape);
      if (!(unit > 0.0)) throw std::invalid_argument("spectrum has no power in 360-830 nm");
      return shape * (value / unit);
    }
    return scale_to_photometric(shape, value);
  } catch (const std::invalid_argument& e) {
    throw SceneError(o.file() + ": " + o.key_path(key) + ": " + e.what());
  }
}

glm::vec3 nonzero(JsonObject& o, const std::string& key) {
  const glm::vec3 v = o.vec3(key);
  if (!(v.x != 0.0f || v.y != 0.0f || v.z != 0.0f)) o.fail(key, "a non-zero vector");
  return v;
}

ShapeDescription parse_shape(JsonObject o, const SceneDescription& scene) {
  ShapeDescription d;
  d.key_path = o.path();
  const std::string type = o.string("type");
  try {
    if (type == "rectangle") {
      Rectangle r{o.vec3("corner"), o.vec3("edge1"), o.vec3("edge2")};
      r.validate();
      d.geometry = r;
    } else if (type == "disk") {
      Disk k{o.vec3("center"), nonzero(o, "normal"), static_cast<float>(o.number("radius", NumberRange::positive()))};
      k.validate();
      d.geometry = k;
    } else if (type == "sphere") {
      Sphere s{o.vec3("center"), static_cast<float>(o.number("radius", NumberRange::positive()))};
      s.validate();
      d.geometry = s;
    } else if (type == "mesh") {
      TriangleMesh m;
      const auto p = o.numbers("positions");
      if (p.size() % 3 != 0 || p.empty()) o.fail("positions", "a flat array of x, y, z triples");
      for (std::size_t i = 0; i < p.size(); i += 3)
        m.positions.emplace_back(static_cast<float>(p[i]), static_cast<float>(p[i + 1]), static_cast<float>(p[i + 2]));
      const auto idx = o.numbers("indices", {0.0, 4294967295.0});
      if (idx.size() % 3 != 0 || idx.empty()) o.fail("indices", "a flat array of vertex index triples");
      for (double i : idx) {
        if (i != static_cast<double>(static_cast<std::uint32_t>(i)) || i >= static_cast<double>(m.positions.size()))
          o.fail("indices", "integers below the vertex count " + std::to_string(m.positions.size()));
        m.indices.push_back(static_cast<std::uint32_t>(i));
      }
      m.validate();
      d.geometry = std::move(m);
    } else {
      o.fail("type", "a shape type (rectangle, disk, sphere, mesh, gltf)");
    }
  } catch (const std::invalid_argument& e) {
    throw SceneError(o.file() + ": " + o.path() + ": " + e.what());
  }
  d.material = o.string_or("material", "");
  if (!d.material.empty() && !scene.materials.count(d.material)) o.fail("material", "the name of a material in \"materials\"");
  if (auto e = o.optional_raw("emission")) {
    JsonObject eo(*e, o.key_path("emission"), o.file());
    const Spectrum shape = parse_spectrum(eo.raw("spectrum"), SpectrumRole::emission, eo.key_path("spectrum"), o.file());
    d.two_sided = eo.boolean_or("two_sided", false);
    const double area = std::visit([](const auto& g) { return g.area(); }, d.geometry);
    const double sides = d.two_sided ? 2.0 : 1.0;
    // flux (lm) or power (W) of the whole shape: L = Phi / (pi A), per side.
    d.emission = absolute_spectrum(eo, shape, {{"luminance", 1.0}, {"flux", std::numbers::pi * area * sides},
                                               {"radiance", 1.0}, {"power", std::numbers::pi * area * sides}});
    eo.finish();
  }
  if (d.material.empty() && !d.emission) o.fail("material", "a material (only emitting shapes may omit it)");
  o.finish();
  return d;
}

// {"type": "goniometric", "file": "lamp.ies" | "lamp.ldt", "position": [...],
//  "rotate": [rx, ry, rz] (degrees, R = Rz Ry Rx as in "transform"), "flux": lm (optional rescale),
//  "tilt_deg": the luminaire's tilt for an IES file's tilt data (default 0)}.
// The luminaire's nadir (gamma = 0) points along -y and C = 0 along +x before rotation.
std::shared_ptr<const Light> parse_goniometric(JsonObject& o, const Spectrum& shape) {
  const std::string file = o.string("file");
  const std::filesystem::path p(file);
  const std::string path = p.is_absolute() ? p.string() : (std::filesystem::path(o.file()).parent_path() / p).string();
  const glm::vec3 position = o.vec3("position");
  const glm::vec3 rotate = o.vec3_or("rotate", glm::vec3(0.0f));
  const auto flux = o.optional_number("flux", NumberRange::positive());
  const double tilt_deg = o.optional_number("tilt_deg", NumberRange{0.0, 180.0, false}).value_or(0.0);
  const glm::dmat4 m = compose_transform(glm::dvec3(0.0), glm::dvec3(rotate), glm::dvec3(1.0));
  const glm::mat3 rotation = glm::mat3(glm::dmat3(m));
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!std::filesystem::exists(path)) o.fail("file", "an existing IES or EULUMDAT file (" + path + " not found)");
  try {
    if (ext == ".ies") {
      const IesFile ies = read_ies_file(path);
      try {
        (void)ies.tilt_factor(tilt_deg);
      } catch (const std::invalid_argument& e) {
        throw SceneError(o.file() + ": " + o.key_path("tilt_deg") + ": " + e.what());
      }
      return std::make_shared<GoniometricLight>(GoniometricLight::from_ies(ies, position, rotation, shape, flux, tilt_deg));
    }
    if (ext == ".ldt")
      return std::make_shared<GoniometricLight>(
          GoniometricLight::from_eulumdat(read_eulumdat_file(path), position, rotation, shape, flux));
  } catch (const std::invalid_argument& e) {
    throw SceneError(o.file() + ": " + o.key_path("file") + ": " + e.what());
  }
  o.fail("file", "a file ending in .ies (IES LM-63) or .ldt (EULUMDAT)");
}

LightDescription parse_light(JsonObject o) {
  LightDescription l;
  l.key_path = o.path();
  const std::string type = o.string("type");
  const auto spectrum_json = o.optional_raw("spectrum");
  const Spectrum shape = spectrum_json ? parse_spectrum(*spectrum_json, SpectrumRole::emission, o.key_path("spectrum"), o.file())
                                       : *cie_illuminant("D65");
  if (type == "point") {
    l.kind = LightDescription::Kind::point;
    l.position = o.vec3("position");
    l.spectrum = absolute_spectrum(o, shape, {{"intensity", 1.0}, {"flux", 4.0 * std::numbers::pi},
                                              {"radiant_intensity", 1.0}, {"power", 4.0 * std::numbers::pi}});
  } else if (type == "environment") {
    l.kind = LightDescription::Kind::environment;
    l.spectrum = absolute_spectrum(o, shape, {{"luminance", 1.0}, {"radiance", 1.0}});
  } else if (type == "spot") {
    l.kind = LightDescription::Kind::spot;
    l.position = o.vec3("position");
    l.direction = nonzero(o, "direction");
    const double cone = o.number("cone_angle", {0.0, 180.0, true});
    const double falloff = o.number_or("falloff_start", cone, {0.0, cone});
    l.cone_angle_deg = static_cast<float>(cone);
    l.falloff_start_deg = static_cast<float>(falloff);
    constexpr double k = std::numbers::pi / 180.0;
    // flux (lm) or power (W) of the beam: the axial intensity times the beam's solid angle.
    const double beam = spot_beam_solid_angle(cone * k, falloff * k);
    l.spectrum = absolute_spectrum(o, shape, {{"intensity", 1.0}, {"flux", beam}, {"radiant_intensity", 1.0}, {"power", beam}});
  } else if (type == "directional") {
    l.kind = LightDescription::Kind::directional;
    l.direction = nonzero(o, "direction");
    const double diameter = o.number_or("angular_diameter", 0.0, {0.0, 180.0});
    if (diameter >= 180.0) o.fail("angular_diameter", "an angle in [0, 180) degrees");
    l.angular_diameter_deg = static_cast<float>(diameter);
    l.spectrum = absolute_spectrum(o, shape, {{"illuminance", 1.0}, {"irradiance", 1.0}});
  } else if (type == "overcast_sky") {
    // CIE standard overcast sky: L(theta) = L_z (1 + 2 sin(elevation)) / 3, given by its zenith
    // luminance or by the unobstructed horizontal illuminance E_h = 7 pi L_z / 9.
    l.kind = LightDescription::Kind::overcast_sky;
    l.spectrum = shape;
    const std::string key = o.one_of({"zenith_luminance", "horizontal_illuminance"}, true);
    const double v = o.number(key, NumberRange::positive());
    l.zenith_luminance = key == "zenith_luminance" ? v : CieOvercastSky::zenith_luminance(Illuminance{v}).value;
    if (o.has("up")) l.up = glm::normalize(nonzero(o, "up"));
    else o.optional_raw("up");
  } else if (type == "goniometric") {
    l.kind = LightDescription::Kind::goniometric;
    l.prebuilt = parse_goniometric(o, spectrum_json ? shape : *cie_illuminant("A"));
  } else {
    o.fail("type", "a light type (point, spot, directional, environment, overcast_sky, goniometric)");
  }
  o.finish();
  return l;
}

// {"type": "gltf", "file": ..., "transform": {...}}: appends the file's shapes,
// materials and lights (scenes/gltf_loader.h).
void parse_gltf_shape(JsonObject o, SceneDescription& scene) {
  o.string("type");
  const std::string file = o.string("file");
  if (file.empty()) o.fail("file", "the path of a .gltf or .glb file");
  GltfSource source;
  source.name = file;
  source.key_path = o.path();
  const std::filesystem::path p(file);
  source.path = p.is_absolute() ? p.string() : (std::filesystem::path(o.file()).parent_path() / p).string();
  if (auto t = o.optional_raw("transform")) source.placement = parse_transform(JsonObject(*t, o.key_path("transform"), o.file()));
  o.finish();
  import_gltf(source, scene);
}

bool is_gltf_shape(const nlohmann::json& j) {
  return j.is_object() && j.contains("type") && j["type"].is_string() && j["type"].get<std::string>() == "gltf";
}

}  // namespace

SceneDescription parse_scene(const std::string& text, const std::string& file) {
  const nlohmann::json j = parse_json_document(text, file);
  SceneDescription scene;
  scene.file = file;
  JsonObject top(j, "", file);
  // A glTF camera is chosen once the shapes (and their glTF files) are read (scenes/gltf_camera.h).
  std::optional<GltfCameraRequest> gltf_camera;
  if (auto c = top.optional_raw("camera")) {
    if (is_gltf_camera_request(*c)) gltf_camera = parse_gltf_camera_request(*c, "camera", file);
    else scene.camera = parse_camera(JsonObject(*c, "camera", file));
  }
  if (auto r = top.optional_raw("render")) scene.render = parse_render(JsonObject(*r, "render", file));
  if (auto m = top.optional_raw("materials")) {
    JsonObject mats(*m, "materials", file);
    for (auto it = m->begin(); it != m->end(); ++it) {
      scene.materials[it.key()] = parse_material(JsonObject(it.value(), "materials." + it.key(), file));
      mats.optional_raw(it.key());
    }
    mats.finish();
  }
  if (top.has("shapes")) {
    const auto shapes = top.array("shapes");
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      JsonObject o(shapes[i], "shapes[" + std::to_string(i) + "]", file);
      if (is_gltf_shape(shapes[i]))
        parse_gltf_shape(std::move(o), scene);
      else
        scene.shapes.push_back(parse_shape(std::move(o), scene));
    }
  } else {
    top.optional_raw("shapes");
  }
  if (top.has("lights")) {
    const auto lights = top.array("lights");
    for (std::size_t i = 0; i < lights.size(); ++i)
      scene.lights.push_back(parse_light(JsonObject(lights[i], "lights[" + std::to_string(i) + "]", file)));
  } else {
    top.optional_raw("lights");
  }
  if (top.has("probes")) {
    const auto probes = top.array("probes");
    for (std::size_t i = 0; i < probes.size(); ++i) {
      scene.probes.push_back(parse_probe(JsonObject(probes[i], "probes[" + std::to_string(i) + "]", file)));
      for (std::size_t k = 0; k < i; ++k)
        if (scene.probes[k].name == scene.probes[i].name)
          throw SceneError(file + ": probes[" + std::to_string(i) + "].name: expected a unique name, \"" +
                           scene.probes[i].name + "\" is also probes[" + std::to_string(k) + "]");
    }
  } else {
    top.optional_raw("probes");
  }
  // Free text for the reader of the file (provenance, notes).
  if (const auto d = top.optional_raw("description"); d && !d->is_string()) top.fail("description", "a string");
  top.finish();
  choose_gltf_camera(gltf_camera, scene);
  return scene;
}

SceneDescription load_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

}  // namespace candela
