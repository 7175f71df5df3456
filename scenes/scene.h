#pragma once
// A scene prepared for rendering and measurement: the Embree geometry, the
// material and emitter of every shape, the lights and the light sampler.
// Built once from a SceneDescription, then read-only (safe to share between
// threads).

#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "geometry/geometry_scene.h"
#include "lights/area_light.h"
#include "materials/lambert.h"
#include "materials/sampled_lambert.h"
#include "lights/infinite_light.h"
#include "lights/light_sampler.h"
#include "lights/point_light.h"
#include "scenes/scene_description.h"
#include "spectral/wavelength_distribution.h"

namespace candela {

struct ShapeBinding {
  const Bsdf* bsdf = nullptr;             // null: the shape only emits (black)
  const AreaLight* emitter = nullptr;     // null: it does not emit
  // Set for glTF textured materials: the BSDF varies over the surface (see bsdf_at below); bsdf is then the
  // untextured fallback (the material's factors alone).
  const TexturedMaterial* textured = nullptr;
  // Set when bsdf is a plain (untextured) Lambert: an integrator that evaluates and samples the BSDF at one
  // vertex with the same wavelengths can look its reflectance up once (lambert_at below).
  const Lambert* lambert = nullptr;
};

// The BSDF at a hit: the shape's own, or for a textured material the one at the hit's texture coordinates,
// built in storage for the wavelengths lambda (a normal map also bends hit's shading normal and tangent).
// Untextured shapes take one branch more than reading binding.bsdf, nothing else.
inline const Bsdf* bsdf_at(const ShapeBinding& binding, SurfaceHit& hit, const SampledWavelengths& lambda,
                           HitBsdf& storage) {
  if (!binding.textured) return binding.bsdf;
  return &binding.textured->at(hit, lambda, storage);
}

// The shape's Lambert with its reflectance looked up once for the wavelengths lambda, built in storage (which
// must outlive it); the same values as binding.lambert's eval and sample give for these wavelengths. For a
// vertex whose BSDF is evaluated (next-event estimation) and sampled (the next direction) with one set of
// wavelengths, this saves one spectrum lookup. Not for a BSDF kept beyond the vertex or evaluated at other
// wavelengths (a photon's). Needs binding.lambert.
inline const Bsdf& lambert_at(const ShapeBinding& binding, const SampledWavelengths& lambda, HitBsdf& storage) {
  return storage.bsdf.emplace<SampledLambert>(binding.lambert->reflectance(lambda));
}

class Scene {
 public:
  // Throws SceneError for geometry Embree or validation rejects.
  static std::unique_ptr<Scene> build(const SceneDescription& description, LightSelection selection = LightSelection::power);

  const GeometryScene& geometry() const { return *geometry_; }
  const ShapeBinding& binding(std::uint32_t shape_index) const { return bindings_[shape_index]; }
  // Next-event estimation's choice of a light, with the selection passed to build().
  const LightSampler& light_sampler() const { return sampler_; }
  // Photon emission's choice of a light: always in proportion to radiant
  // power over lights(), whatever build() was given, so that every photon
  // carries about the same power. Same indices as lights().
  const LightSampler& emission_sampler() const { return emission_sampler_; }
  const std::vector<const Light*>& lights() const { return lights_; }
  // The lights at infinity (uniform environments, skies, directional lights
  // with an angular diameter), in scene order; all of them are also in
  // lights(). Every ray that escapes the scene sees each.
  const std::vector<const InfiniteLight*>& infinite_lights() const { return infinite_lights_; }
  // The largest absolute coordinate of any shape (of their bounding box; 0
  // without shapes): float rounding of a surface point, in the intersection
  // and in the shape's own vertices, is bounded in proportion to it.
  float coordinate_magnitude() const { return coordinate_magnitude_; }
  // The axis-aligned bounding box of the shapes (spheres and disks by their
  // centre +- radius); both zero without shapes.
  const glm::vec3& bounds_min() const { return bounds_min_; }
  const glm::vec3& bounds_max() const { return bounds_max_; }
  // The sphere about that box (centre, half its diagonal, at least 1e-3;
  // origin and 1 without shapes): the lights at infinity (environments, skies,
  // directional lights) start their photons on its disks and count their
  // radiant power through it.
  const glm::vec3& bounding_centre() const { return bounding_centre_; }
  float bounding_radius() const { return bounding_radius_; }
  // The density every integrator draws the paths' wavelengths from: the
  // strategy of the description's render.wavelengths, built here from the
  // lights (emission_spectrum, radiant_power) for adaptive.
  const WavelengthDistribution& wavelengths() const { return wavelengths_; }
  bool has_specular() const { return has_specular_; }
  bool has_dispersion() const { return has_dispersion_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // For MIS: the index of a light in light_sampler().
  std::size_t light_index(const Light* light) const;

 private:
  Scene() = default;
  std::unique_ptr<GeometryScene> geometry_;
  std::vector<std::shared_ptr<const Bsdf>> materials_;
  std::vector<std::shared_ptr<const TexturedMaterial>> textured_materials_;
  std::vector<ShapeBinding> bindings_;
  std::vector<std::unique_ptr<AreaLight>> area_lights_;
  std::vector<std::unique_ptr<PointLight>> point_lights_;
  std::vector<std::unique_ptr<const Light>> other_lights_;  // spot, directional, environment, sky
  std::vector<std::shared_ptr<const Light>> shared_lights_;  // built at load time (goniometric)
  std::vector<const InfiniteLight*> infinite_lights_;       // owned by other_lights_
  std::vector<const Light*> lights_;
  LightSampler sampler_;
  LightSampler emission_sampler_;
  WavelengthDistribution wavelengths_;
  float coordinate_magnitude_ = 0.0f;
  glm::vec3 bounds_min_{0.0f}, bounds_max_{0.0f};
  glm::vec3 bounding_centre_{0.0f};
  float bounding_radius_ = 1.0f;
  bool has_specular_ = false;
  bool has_dispersion_ = false;
  std::vector<std::string> warnings_;
};

}  // namespace candela
