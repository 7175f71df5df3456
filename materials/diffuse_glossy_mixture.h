#pragma once
// The diffuse + glossy mixture of the course: the one implementation of
// eval(), pdf(), sample() and sample_importance() behind phong.h,
// blinn_phong.h, modified_phong.h, modified_blinn_phong.h and ward.h, which
// differ only in their glossy lobe g:
//
//   f(wo, wi) = kd / pi + ks g(wo, wi),
//
// with kd the diffuse albedo rho_d (the course's k_d = rho_d / pi) and ks the
// glossy weight, both spectra, and g the glossy lobe per unit ks.
//
// Sampling (global-illumination lecture, "Вторичное освещение - 7, 8"): the
// diffuse lobe with probability q1 = mean of kd over the path's wavelengths,
// cosine weighted; the glossy lobe with q2 = mean of ks times the lobe's
// largest albedo per unit ks (Lobe::max_energy()), drawn by Lobe::sample();
// otherwise absorbed (nullopt: the course's q3 = 1 - q1 - q2), as are
// directions below the surface. pdf() is the mixture q1 cos(wi) / pi + q2 p_g,
// and sample() returns the full f and that pdf for the float direction it
// returns, computed exactly as eval() and pdf() compute them, so weight() =
// f cos / pdf is the one-sample mixture estimator. If q1 + q2 > 1 (parameters
// that conserve nothing) both are scaled to sum to 1 (lobe_probabilities()).
//
// Both sides reflect (bsdf.h): for wo.z < 0 the frame is mirrored (z -> -z;
// x and y, e.g. anisotropy axes, are kept), so a lobe only sees wo.z > 0, and
// it computes in double (glossy_lobe.h).
//
// A lobe is a small value type (the GlossyLobe concept), for o = wo and i = wi
// unit vectors in the upper frame:
//   double value(o, i)        g per unit ks (both o.z, i.z > 0);
//   double pdf(o, i)          the solid-angle density with which sample() draws i;
//   glm::dvec3 sample(o, u)   a direction drawn with that density from u in [0, 1)^2
//                             (one with z <= 0, e.g. the zero vector, is absorbed);
//   double max_energy()       the largest glossy albedo ∫ g cos(wi) dwi over wo, per unit ks;
//   static bool kReciprocal   g(o, i) = g(i, o); if not, particles scatter with the
//                             adjoint (sample_importance() below).
//
// A model derives from DiffuseGlossyMixture<ItsLobe>, checks its parameters
// and describes itself. Its .cpp defines the lobe's functions and then
// instantiates the mixture (template class DiffuseGlossyMixture<ItsLobe>;),
// and its header declares that instantiation extern, so that the lobe is
// compiled, and inlined into the mixture, in that one place.

#include <concepts>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <utility>

#include "materials/bsdf.h"
#include "materials/glossy_lobe.h"
#include "spectral/spectrum.h"

namespace candela {

template <class L>
concept GlossyLobe = requires(const L& lobe, const glm::dvec3& w, const glm::vec2& u) {
  { lobe.value(w, w) } -> std::same_as<double>;
  { lobe.pdf(w, w) } -> std::same_as<double>;
  { lobe.sample(w, u) } -> std::same_as<glm::dvec3>;
  { lobe.max_energy() } -> std::same_as<double>;
  { L::kReciprocal } -> std::convertible_to<bool>;
};

template <GlossyLobe Lobe>
class DiffuseGlossyMixture : public Bsdf {
 public:
  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  // For particles (photons). A reciprocal lobe needs nothing else: this is
  // sample(). A non-reciprocal one (the course's original Phong and
  // Blinn-Phong) scatters the particle with the adjoint BSDF
  // f*(wo, wi) = f(wi, wo) (Veach 1997, "Robust Monte Carlo methods for light
  // transport simulation", ch. 3 and 5): the same lobes and densities as
  // sample() (their glossy lobes are symmetric in the two directions' roles up
  // to the 1 / cos factor, which is constant for a given wo), with f = eval(wi, wo).
  // So Bsdf's defaults eval_importance = eval(wi, wo) and pdf_importance = pdf
  // describe it exactly (bit for bit for the non-reciprocal lobes), and the
  // mixture overrides neither.
  std::optional<BsdfSample> sample_importance(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                              SampledWavelengths& lambda) const override;

 protected:
  DiffuseGlossyMixture(Spectrum diffuse, Spectrum glossy, Lobe glossy_lobe)
      : kd_(std::move(diffuse)), ks_(std::move(glossy)), lobe_(std::move(glossy_lobe)) {}

  const Spectrum& kd() const { return kd_; }
  const Spectrum& ks() const { return ks_; }
  const Lobe& lobe() const { return lobe_; }

 private:
  // q1 = mean kd over the path's wavelengths, q2 = mean ks times the largest glossy albedo per unit ks.
  LobeProbabilities probabilities(const SampledSpectrum& kd_sampled, const SampledSpectrum& ks_sampled) const {
    return lobe_probabilities(kd_sampled.average(), ks_sampled.average() * lobe_.max_energy());
  }

  Spectrum kd_, ks_;
  Lobe lobe_;
};

template <GlossyLobe Lobe>
SampledSpectrum DiffuseGlossyMixture<Lobe>::eval(const glm::vec3& wo, const glm::vec3& wi,
                                                 const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return SampledSpectrum(0.0f);
  const bool flip = wo.z < 0.0f;  // both sides reflect (bsdf.h)
  return diffuse_plus_glossy(kd_.sample(lambda), ks_.sample(lambda),
                             lobe_.value(upper_frame(wo, flip), upper_frame(wi, flip)));
}

template <GlossyLobe Lobe>
float DiffuseGlossyMixture<Lobe>::pdf(const glm::vec3& wo, const glm::vec3& wi,
                                      const SampledWavelengths& lambda) const {
  if (!same_hemisphere(wo, wi)) return 0.0f;
  const bool flip = wo.z < 0.0f;
  const glm::dvec3 o = upper_frame(wo, flip), i = upper_frame(wi, flip);
  return mixture_pdf(probabilities(kd_.sample(lambda), ks_.sample(lambda)), i.z, lobe_.pdf(o, i));
}

template <GlossyLobe Lobe>
std::optional<BsdfSample> DiffuseGlossyMixture<Lobe>::sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                                             SampledWavelengths& lambda) const {
  if (wo.z == 0.0f) return std::nullopt;
  const bool flip = wo.z < 0.0f;
  const glm::dvec3 o = upper_frame(wo, flip);
  const SampledSpectrum kd = kd_.sample(lambda), ks = ks_.sample(lambda);
  const LobeProbabilities q = probabilities(kd, ks);
  glm::dvec3 i;
  if (u_lobe < q.diffuse) {
    i = sample_cosine_hemisphere_d(u);
  } else if (u_lobe < q.diffuse + q.glossy) {
    i = lobe_.sample(o, u);
  } else {
    return std::nullopt;  // absorbed (q3)
  }
  if (!(i.z > 0.0)) return std::nullopt;  // below the surface: absorbed
  BsdfSample s;
  s.wi = caller_frame(i, flip);
  // pdf and f of the float direction returned, exactly as pdf() and eval() compute them.
  const glm::dvec3 i_returned = upper_frame(s.wi, flip);
  if (!(i_returned.z > 0.0)) return std::nullopt;
  s.pdf = mixture_pdf(q, i_returned.z, lobe_.pdf(o, i_returned));
  if (!(s.pdf > 0.0f)) return std::nullopt;
  s.f = diffuse_plus_glossy(kd, ks, lobe_.value(o, i_returned));  // the full BSDF: weight() is the mixture estimator
  return s;
}

template <GlossyLobe Lobe>
std::optional<BsdfSample> DiffuseGlossyMixture<Lobe>::sample_importance(const glm::vec3& wo, float u_lobe,
                                                                        const glm::vec2& u,
                                                                        SampledWavelengths& lambda) const {
  // Qualified calls: no virtual dispatch (the models are final and override neither).
  std::optional<BsdfSample> s = DiffuseGlossyMixture::sample(wo, u_lobe, u, lambda);
  if constexpr (!Lobe::kReciprocal) {
    if (s) s->f = DiffuseGlossyMixture::eval(s->wi, wo, lambda);  // the adjoint, sampled with sample()'s density
  }
  return s;
}

}  // namespace candela
