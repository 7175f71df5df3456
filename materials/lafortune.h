#pragma once
// The Lafortune model (Lafortune, Foo, Torrance & Greenberg 1997,
// "Non-linear approximation of reflectance functions", SIGGRAPH 97):
// a diffuse term plus generalised cosine lobes,
//
//   f(wo, wi) = kd / pi + sum_i ks_i max(0, C_x,i wo.x wi.x + C_y,i wo.y wi.y + C_z,i wo.z wi.z)^{n_i},
//
// in the local shading frame (x = the tangent, z = the normal; both sides
// reflect by mirroring z, which leaves every lobe unchanged). Reciprocal
// (symmetric in wo and wi). C = (-1, -1, 1) is a Phong lobe around the mirror
// direction, C_x = C_y = C_z > 0 a retro-reflective lobe, |C_x| > C_z an
// off-specular lobe that grows toward grazing, C_x != C_y an anisotropic one.
//
// Parameters: kd in [0, 1] (the diffuse albedo); per lobe a spectral weight
// ks in [0, 1] (ks = 1 is the lobe exactly as the paper writes it: the
// magnitude is in C), finite C and n in [0, 1e6]; at most 8 lobes.
//
// Energy: with a = (C_x wo.x, C_y wo.y, C_z wo.z) the lobe is
// |a|^n cos^n(wi, a / |a|), so its directional albedo seen from wo is exactly
//   A(wo) = |a|^n I_n(a_z / |a|),   I_n(t) = ∫_{H+} max(0, cos(wi, axis))^n cos(wi) dwi
// for an axis with z component t (I_n(1) = 2 pi / (n + 2), I_n(0) =
// B((n + 1) / 2, 3 / 2), I_n(-1) = 0). I_n is integrated numerically at load
// (a 513-point table in t, denser around t = 0 for sharp lobes; linear
// interpolation, relative error below 1e-4), and the lobe's largest albedo
// M = max over wo of A(wo) is found by a grid search with local refinement on
// the exact integral. The load-time check is kd + sum_i ks_i M_i <= 1 at every
// wavelength (360-830 nm, 1 nm): sufficient for conservation, and exact for a
// single lobe whose albedo peaks at normal incidence (Phong-like lobes).
//
// Sampling: the diffuse lobe with probability q_d = mean of kd over the path's
// wavelengths (cosine weighted); lobe i with q_i = mean of ks_i times A_i(wo),
// the lobe's albedo at this wo (an estimate of its reflected energy, as in the
// course's q2 but per direction: Lafortune lobes change their energy strongly
// with wo); otherwise absorbed (nullopt). A lobe draws wi proportional to
// cos^n around its axis a / |a| (Lafortune & Willems 1994); directions below
// the surface are absorbed. pdf() is the exact mixture q_d p_d + sum q_i p_i.
// The q's sum to at most 1 by the load-time check (and are scaled down if the
// table's interpolation error pushes the sum above 1).

#include <cstddef>
#include <vector>

#include "materials/bsdf.h"
#include "spectral/spectrum.h"

namespace candela {

struct LafortuneLobe {
  Spectrum ks = constant_spectrum(1.0);   // spectral weight in [0, 1]
  double cx = -1.0, cy = -1.0, cz = 1.0;  // the lobe's coefficients
  double n = 1.0;                         // the exponent, in [0, 1e6]
};

class Lafortune final : public Bsdf {
 public:
  static constexpr std::size_t kMaxLobes = 8;

  // Throws std::invalid_argument ("lafortune: ...") for kd or a lobe's ks
  // outside [0, 1] anywhere in 360-830 nm, a non-finite C, n negative, NaN,
  // infinite or above 1e6, more than 8 lobes, or kd + sum_i ks_i M_i > 1 at
  // some wavelength.
  Lafortune(Spectrum kd, std::vector<LafortuneLobe> lobes);

  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& lambda) const override;
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& lambda) const override;
  // "lafortune (reciprocal, energy conserving; kd ...; lobe ks ..., C (cx, cy, cz), n ...; ...)"
  std::string describe() const override;

  std::size_t lobe_count() const { return lobes_.size(); }
  // A_i(wo) per unit ks: lobe i's directional albedo seen from wo (from the load-time table).
  double lobe_albedo(std::size_t i, const glm::vec3& wo) const;
  // M_i per unit ks: the largest of A_i over all wo (used by the energy check).
  double max_lobe_albedo(std::size_t i) const { return lobes_[i].max_albedo; }
  // I_n(t) above, by quadrature (exposed for tests).
  static double clipped_lobe_integral(double n, double t);

 private:
  struct Lobe {
    Spectrum ks;
    double cx, cy, cz, n;
    std::vector<double> table;  // I_n at t = sinh(kappa x) / sinh(kappa), x = -1 + 2 k / (size - 1)
    double kappa = 0.0;
    double max_albedo = 0.0;
  };
  // A_i(o) for o in the upper frame.
  static double albedo(const Lobe& lobe, double ox, double oy, double oz);
  // With o, i in the upper frame and kd, ks[] sampled at the path's wavelengths:
  // q_d and q_i (one per lobe) at o; f(o, i); the mixture density at i.
  void probabilities(const glm::dvec3& o, const SampledSpectrum& kd, const SampledSpectrum* ks, double& q_diffuse,
                     double* q_lobes) const;
  SampledSpectrum value(const glm::dvec3& o, const glm::dvec3& i, const SampledSpectrum& kd,
                        const SampledSpectrum* ks) const;
  float density(const glm::dvec3& o, const glm::dvec3& i, double q_diffuse, const double* q) const;

  Spectrum kd_;
  std::vector<Lobe> lobes_;
};

}  // namespace candela
