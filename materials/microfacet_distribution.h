#pragma once
// Isotropic microfacet normal distributions with the Smith masking-shadowing
// function, in the local shading frame (z = macro-surface normal, directions
// on the upper side, z > 0).
//
//   ggx      Trowbridge-Reitz / GGX (Walter et al. 2007), sampled by its
//            distribution of visible normals (Heitz 2018, "Sampling the GGX
//            Distribution of Visible Normals", JCGT 7(4)).
//   beckmann Beckmann (Walter et al. 2007), sampled by its distribution of
//            visible normals too, in slope space (Heitz & d'Eon 2014,
//            "Importance Sampling Microfacet-Based BSDFs using the
//            Distribution of Visible Normals"), the x slope by a safeguarded
//            Newton inversion of its marginal.
//
// Masking-shadowing is Smith's height-correlated form (Heitz 2014,
// "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs",
// JCGT 3(2)): G2 = 1 / (1 + Lambda(wo) + Lambda(wi)).
//
// Roughness: alpha is the distributions' width parameter (the RMS slope for
// Beckmann), in (0, 1]. A perceptual "roughness" r in (0, 1] maps to alpha =
// r^2 (Burley 2012; glTF 2.0 metallic-roughness). Values below kMinAlpha are
// raised to it so that D stays finite in single precision.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <string_view>

namespace candela {

enum class MicrofacetType { ggx, beckmann };

// "ggx" (also "trowbridge-reitz") or "beckmann"; throws std::invalid_argument otherwise.
MicrofacetType microfacet_type_from_name(std::string_view name);
const char* microfacet_type_name(MicrofacetType type);

class MicrofacetDistribution {
 public:
  static constexpr float kMinAlpha = 1e-4f;

  // Throws std::invalid_argument, naming owner (the model using it) and alpha,
  // unless alpha is in (0, 1].
  MicrofacetDistribution(MicrofacetType type, float alpha, std::string_view owner = "microfacet distribution");

  // alpha = roughness^2; throws unless roughness is in (0, 1].
  static float alpha_from_roughness(float roughness);

  MicrofacetType type() const { return type_; }
  float alpha() const { return alpha_; }

  // The normal distribution D(wm) (per unit solid angle of wm, normalised so
  // that the integral of D(wm) cos(theta_m) is 1); 0 for wm.z <= 0.
  float d(const glm::vec3& wm) const;
  // Smith's Lambda(w); G1(w) = 1 / (1 + Lambda(w)).
  double smith_lambda(const glm::vec3& w) const;
  float g1(const glm::vec3& w) const;
  // Height-correlated masking-shadowing G2(wo, wi) (w.z > 0 for both; the
  // facet-side conditions wo.wm > 0, wi.wm > 0 are the caller's).
  float g2(const glm::vec3& wo, const glm::vec3& wi) const;
  // Distribution of visible normals D_w(wm) = G1(w) max(0, w.wm) D(wm) / w.z (Heitz 2014; Heitz 2018).
  float visible_d(const glm::vec3& w, const glm::vec3& wm) const;

  // A micro-normal for the view w (w.z > 0), drawn from the distribution of
  // visible normals, and that solid-angle density D_w(wm).
  glm::vec3 sample_wm(const glm::vec3& w, const glm::vec2& u) const;
  float pdf_wm(const glm::vec3& w, const glm::vec3& wm) const;

  std::string describe() const;

 private:
  glm::vec3 sample_beckmann_visible(const glm::vec3& w, const glm::vec2& u) const;

  MicrofacetType type_;
  float alpha_;
};

}  // namespace candela
