#pragma once
// Particle (importance) scattering at a surface whose shading normal differs
// from its geometric one: the one place where a particle tracer (photon
// mapper, light tracer) turns an importance-mode BsdfSample (bsdf.h) into the
// factor its power is multiplied by.
//
// Why a correction. Candela shades with the shading normal ns: the path
// tracer's scattering integral is L(wo) = ∫ f(wo, wi) L(wi) |wi.ns| dwi (bsdf.h's
// radiance convention). Measured in the true geometry (projected solid angle
// about the geometric normal ng, in which the path integral and a particle's
// area densities are written) that is the BSDF
//
//   f_g(wo, wi) = f(wo, wi) |wi.ns| / |wi.ng|,
//
// which is not reciprocal even when f is. A particle must scatter with its
// adjoint f_g(wi, wo) (Veach 1997, "Robust Monte Carlo methods for light
// transport simulation", section 5.3). In the particle convention of bsdf.h
// (wo where it came from, wi where it goes, f* = eval_importance) a particle
// whose wi was drawn with density pdf gets
//
//   f*(wo, wi) |wo.ns| / |wo.ng| |wi.ng| / pdf
//     = [f*(wo, wi) |wi.ns| / pdf] * |wo.ns| |wi.ng| / (|wo.ng| |wi.ns|),
//
// the bracket being BsdfSample::weight() of sample_importance() (the shading
// cosine, as for radiance) and the second factor Veach's correction (the
// factor of his eq. 5.21). Radiance needs no correction: the path tracer's
// |wi.ns| already is its transport. With the correction, a photon map and a
// path tracer estimate the same f_g, so they converge to the same image.
//
// Light leaks. Where a direction lies on one side of the geometric surface
// and on the other of the shading one (sign(w.ng) != sign(w.ns), ns taken on
// ng's side), the shading frame calls reflection what the geometry calls
// transmission (or the reverse), and the correction's denominator crosses 0.
// Candela's choice: the correction is 0 there (for wo or for wi), and on the
// boundary itself (w.ng = 0 or w.ns = 0), so such a particle is absorbed:
//  * no power leaks through a surface with bent normals (a closed box with
//    smooth-normal walls stays closed to photons);
//  * the result is never NaN or infinite, without a clamp (a clamp would bias
//    the estimate).
// Elsewhere the factor is exact and unbounded, in two places: as 1 / |wo.ng|
// for a particle arriving at a grazing geometric angle (arrivals are
// distributed proportionally to |wo.ng|, projected area, so the expected
// weight stays finite), and as 1 / |wi.ns| for one leaving near the shading
// horizon (a diffuse-like lobe draws wi proportionally to |wi.ns|, so again
// the mean is finite; the variance diverges there only logarithmically, and
// adjoint_transport_test.cpp's 4-sigma energy tests hold). It is rounded
// to float's largest finite value if it would overflow.
// The path tracer (integrators/) does not apply the same rejection today: to
// make both estimators agree also in those configurations it would reject a
// sampled or light direction with !on_consistent_side(). That is its choice.
//
// Orientation: SurfaceHit's normals are never flipped toward the ray, and a
// mesh's interpolated normal may point against the winding's ng; only the
// side of ns relative to ng matters here, so ns is first put on ng's side.
// The correction is symmetric under negating either normal or either direction.

#include <glm/vec3.hpp>

#include "materials/bsdf.h"
#include "spectral/sampled_spectrum.h"

namespace candela {

// True when the world-space direction w lies strictly on the same side of the
// geometric surface (normal ng) and of the shading surface (normal ns, taken
// on ng's side): (w.ng) (w.ns') > 0 with ns' = ns or -ns, ns'.ng >= 0.
bool on_consistent_side(const glm::vec3& w, const glm::vec3& ng, const glm::vec3& ns);

// Veach's correction |wo.ns| |wi.ng| / (|wo.ng| |wi.ns|) for a particle that
// arrived from wo and leaves in wi (world space, all four unit): exactly 1 when
// ns == ng (or -ng), 0 when wo or wi is not on_consistent_side() (a leak, or a
// direction in either tangent plane), otherwise the exact value, computed in
// double and rounded to a finite float. Never NaN for finite input.
float shading_normal_correction(const glm::vec3& wo_world, const glm::vec3& wi_world, const glm::vec3& ng,
                                const glm::vec3& ns);

// The factor a particle's power is multiplied by when it scatters: s is the
// result of bsdf.sample_importance(wo_local, ...) in the shading frame whose
// normal is ns, wo_world the arrival direction and wi_world = frame.to_world(s.wi):
//
//   s.weight() * shading_normal_correction(wo_world, wi_world, ng, ns)
//   = f* |cos_s(wi)| / pdf * correction.
//
// Works alike for delta lobes (their weight() is the lobe's weight) and
// carries no 1 / eta'^2 for refraction (importance mode). 0 when s.pdf is not
// positive, or when the correction is 0.
SampledSpectrum particle_scattering_weight(const BsdfSample& s, const glm::vec3& wo_world,
                                           const glm::vec3& wi_world, const glm::vec3& ng, const glm::vec3& ns);

}  // namespace candela
