#pragma once
// A diffuse emitter attached to a shape of the geometry scene: uniform
// spectral radiance L(lambda) leaving the side the shape's normal points to
// (or both sides). Sampled by solid angle from the receiving point where the
// shape allows it (spheres) and by area otherwise, with exact pdfs.
//
// On a triangle mesh the radiance may vary with the texture coordinates
// (textures/textured_emission.h, glTF's emissiveTexture): radiance() then
// reads the texture at the hit's uv, and sampled points get theirs from the
// mesh (geometry/mesh_uv.h). Its power and emission_spectrum() are then the
// area mean of the texture's radiance, estimated at construction from 4096
// stratified points on the mesh (exact for a uniform texture; they only steer
// light selection and the adaptive wavelength density, never an estimate's
// expectation).

#include "geometry/geometry_scene.h"
#include "lights/light.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectrum.h"
#include "textures/textured_emission.h"

#include <memory>

namespace candela {

class AreaLight final : public Light {
 public:
  // geometry must outlive the light (the prepared Scene owns both).
  AreaLight(const GeometryScene* geometry, std::uint32_t shape_index, Spectrum radiance, bool two_sided);
  // Textured: the shape is the triangle mesh `mesh` as it was added to the geometry (the triangle numbering of
  // SurfaceHit::primitive_index and of sampled points; the light keeps a copy).
  AreaLight(const GeometryScene* geometry, std::uint32_t shape_index, TriangleMesh mesh,
            std::shared_ptr<const TexturedEmission> texture, bool two_sided);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  // The solid-angle pdf of sample_li for the point p_light (normal n_light) seen from ctx.
  float pdf_li(const LightSampleContext& ctx, const glm::vec3& p_light, const glm::vec3& n_light) const;
  // Radiance leaving point with normal n toward direction w (unit, away from the surface), at texture
  // coordinates uv (SurfaceHit::uv; only a textured light reads them).
  SampledSpectrum radiance(const glm::vec3& n, const glm::vec3& w, glm::vec2 uv, const SampledWavelengths& lambda) const;
  // The same for an untextured light (a textured one reads uv (0, 0)).
  SampledSpectrum radiance(const glm::vec3& n, const glm::vec3& w, const SampledWavelengths& lambda) const {
    return radiance(n, w, glm::vec2(0.0f), lambda);
  }
  bool is_textured() const { return texture_ != nullptr; }

  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  // The shape's bounding sphere; a Lambertian emitter's peak intensity L A is its power over pi (one side) or
  // 2 pi (two sides).
  std::optional<LightBounds> bounds() const override;
  Spectrum emission_spectrum() const override { return radiance_.spectrum(); }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return false; }
  std::string describe() const override;
  std::uint32_t shape_index() const { return shape_index_; }

 private:
  const GeometryScene* geometry_;
  std::uint32_t shape_index_;
  // The radiance at a sampled point of the shape.
  SampledSpectrum radiance_at(std::uint32_t primitive, const glm::vec3& p, const SampledWavelengths& lambda) const;
  DenseSpectrum radiance_;  // baked for sampling; radiance_.spectrum() is the exact one (textured: the area mean)
  bool two_sided_;
  std::shared_ptr<const TexturedEmission> texture_;
  TriangleMesh mesh_;  // textured only
};

}  // namespace candela
