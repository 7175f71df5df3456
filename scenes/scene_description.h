#pragma once
// A scene as read from its file, validated, in absolute units, before any
// acceleration structure is built. Lengths in metres, angles in degrees.

#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geometry/disk.h"
#include "geometry/rectangle.h"
#include "geometry/sphere.h"
#include "geometry/triangle_mesh.h"
#include "lights/light.h"
#include "materials/bsdf.h"
#include "scenes/gltf_camera.h"
#include "scenes/probe_description.h"
#include "spectral/spectrum.h"
#include "textures/textured_emission.h"
#include "textures/textured_material.h"

namespace candela {

struct CameraDescription {
  glm::vec3 position{0.0f, 1.0f, 3.5f};
  glm::vec3 look_at{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_deg = 40.0f;  // vertical; perspective only
  // "projection": "orthographic" makes the view a parallel projection view_height metres high (plans, elevations).
  bool orthographic = false;
  float view_height = 0.0f;  // m; orthographic only
  // Clipping planes, m along the view direction from position: camera rays see only what lies between them.
  float clip_near = 0.0f, clip_far = std::numeric_limits<float>::infinity();
  int width = 512, height = 512;
};

struct RenderSettings {
  int spp = 64;
  int max_depth = 16;  // scattering events; 1 = direct lighting only
  std::uint64_t seed = 0;
  // Russian-roulette throughput threshold (PathTracerSettings); unset: the
  // command's own default.
  std::optional<double> roulette_threshold;
  // "auto", "path", "photon" or "sppm" (integrators/integrator_plan.h); the command line may override it.
  std::string integrator = "auto";
  // How wavelengths are drawn (spectral/wavelength_distribution.h): render.wavelengths, "adaptive" (default),
  // "visible" or "uniform"; the command line may override it. Scene::build prepares the distribution.
  WavelengthStrategy wavelengths = WavelengthStrategy::adaptive;
  // The path tracer's sampler for camera images (integrators/sampler_kind.h): render.sampler, "owen-sobol"
  // (default) or "independent-lattice"; the command line may override it.
  std::string sampler = "owen-sobol";
};

struct ShapeDescription {
  std::variant<Rectangle, Disk, Sphere, TriangleMesh> geometry;
  std::string material;
  // Absolute emitted spectral radiance (W m^-2 sr^-1 nm^-1), when the shape emits.
  std::optional<Spectrum> emission;
  bool two_sided = false;
  std::string key_path;  // where it was defined, for messages
  // glTF textures (textures/): when set, the material is evaluated per hit from them (`material` is then the
  // untextured fallback made of the factors alone), and the emission varies over the mesh (`emission` is
  // then unused). Meshes only.
  std::shared_ptr<const TexturedMaterial> textured_material;
  std::shared_ptr<const TexturedEmission> emission_texture;
};

struct LightDescription {
  enum class Kind { point, environment, spot, directional, goniometric, overcast_sky } kind = Kind::point;
  glm::vec3 position{0.0f};                  // point, spot
  glm::vec3 direction{0.0f, -1.0f, 0.0f};    // spot: its axis; directional: the direction light travels
  float cone_angle_deg = 45.0f;              // spot: half angle of the beam
  float falloff_start_deg = 45.0f;           // spot: where the falloff to the cone's edge begins
  float angular_diameter_deg = 0.0f;         // directional: 0 is a delta light
  // Absolute: W sr^-1 nm^-1 (point; spot on its axis), W m^-2 nm^-1 on a
  // perpendicular plane (directional) or W m^-2 sr^-1 nm^-1 (environment).
  Spectrum spectrum;
  double zenith_luminance = 0.0;     // overcast_sky, cd/m^2 (spectrum is then the relative shape)
  glm::vec3 up{0.0f, 1.0f, 0.0f};    // overcast_sky: the zenith
  // goniometric: built at load time from its IES or EULUMDAT file (immutable, shared).
  std::shared_ptr<const Light> prebuilt;
  std::string key_path;
};

// A choice made for the user, such as a camera or a light the scene file did
// not give: the commands state text on stderr and store it in their output
// under attribute (e.g. candela.defaultCamera in the EXR header).
struct StatedDefault {
  std::string attribute;
  std::string text;
};

struct SceneDescription {
  std::string file;
  std::optional<CameraDescription> camera;
  RenderSettings render;
  std::map<std::string, std::shared_ptr<const Bsdf>> materials;
  std::vector<ShapeDescription> shapes;
  std::vector<LightDescription> lights;
  std::vector<ProbeDescription> probes;
  std::vector<std::string> warnings;
  // The camera instances of the imported glTF files, in import order (scenes/gltf_camera.h).
  std::vector<GltfCamera> gltf_cameras;
  std::vector<StatedDefault> defaults;
};

}  // namespace candela
