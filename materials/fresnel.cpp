#include "materials/fresnel.h"

#include <algorithm>
#include <cmath>

namespace candela {

float fresnel_dielectric(float cos_theta_i, float eta) {
  double ci = std::clamp(static_cast<double>(cos_theta_i), -1.0, 1.0);
  double e = eta;
  // Light from inside: flip the interface (pbrt-v4, section 9.3, FrDielectric()).
  if (ci < 0.0) {
    e = 1.0 / e;
    ci = -ci;
  }
  // Snell's law n_i sin(theta_i) = n_t sin(theta_t) (Born & Wolf, Principles of
  // Optics, 7th ed., section 1.5.1); sin^2(theta_t) >= 1 is total internal reflection.
  const double sin2_t = (1.0 - ci * ci) / (e * e);
  if (sin2_t >= 1.0) return 1.0f;
  const double ct = std::sqrt(std::max(0.0, 1.0 - sin2_t));
  // Fresnel amplitude reflection coefficients for parallel and perpendicular
  // polarisation, unpolarised reflectance their mean square (Born & Wolf,
  // section 1.5.2; pbrt-v4, section 9.3 "The Fresnel Equations").
  const double r_parl = (e * ci - ct) / (e * ci + ct);
  const double r_perp = (ci - e * ct) / (ci + e * ct);
  return static_cast<float>(std::clamp(0.5 * (r_parl * r_parl + r_perp * r_perp), 0.0, 1.0));
}

SampledSpectrum fresnel_dielectric(float cos_theta_i, const SampledSpectrum& eta) {
  SampledSpectrum r;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) r[i] = fresnel_dielectric(cos_theta_i, eta[i]);
  return r;
}

float fresnel_conductor(float cos_theta_i, float eta, float k) {
  const double c = std::clamp(static_cast<double>(cos_theta_i), 0.0, 1.0);
  const double e = eta, kk = k;
  // The Fresnel equations with a complex relative index n = eta + i k, the
  // complex refraction angle following from Snell's law (pbrt-v4, section 9.3.6
  // "The Fresnel Equations for Conductors", FrComplex(); Born & Wolf, Principles
  // of Optics, 7th ed., section 14.2):
  //   cos_t = sqrt(1 - sin^2_i / n^2),
  //   r_parl = (n cos_i - cos_t) / (n cos_i + cos_t),  r_perp = (cos_i - n cos_t) / (cos_i + n cos_t),
  //   F = (|r_parl|^2 + |r_perp|^2) / 2,
  // with the complex arithmetic written out (|a / b|^2 = |a|^2 / |b|^2, principal square root).
  const double n2_re = e * e - kk * kk, n2_im = 2.0 * e * kk;  // n^2
  const double n2_norm = n2_re * n2_re + n2_im * n2_im;
  if (!(n2_norm > 0.0)) return 1.0f;
  const double s2 = 1.0 - c * c;
  // z = 1 - sin^2_i / n^2 = 1 - sin^2_i conj(n^2) / |n^2|^2
  const double z_re = 1.0 - s2 * n2_re / n2_norm, z_im = s2 * n2_im / n2_norm;
  const double z_abs = std::sqrt(z_re * z_re + z_im * z_im);
  const double ct_re = std::sqrt(std::max(0.0, 0.5 * (z_abs + z_re)));
  const double ct_im = std::copysign(std::sqrt(std::max(0.0, 0.5 * (z_abs - z_re))), z_im);
  // r_parl: a = n cos_i, b = cos_t.
  const double a_re = e * c, a_im = kk * c;
  const double parl_num = (a_re - ct_re) * (a_re - ct_re) + (a_im - ct_im) * (a_im - ct_im);
  const double parl_den = (a_re + ct_re) * (a_re + ct_re) + (a_im + ct_im) * (a_im + ct_im);
  // r_perp: n cos_t.
  const double m_re = e * ct_re - kk * ct_im, m_im = e * ct_im + kk * ct_re;
  const double perp_num = (c - m_re) * (c - m_re) + m_im * m_im;
  const double perp_den = (c + m_re) * (c + m_re) + m_im * m_im;
  if (!(parl_den > 0.0) || !(perp_den > 0.0)) return 1.0f;
  const double f = 0.5 * (parl_num / parl_den + perp_num / perp_den);
  return static_cast<float>(std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 1.0);
}

SampledSpectrum fresnel_conductor(float cos_theta_i, const SampledSpectrum& eta, const SampledSpectrum& k) {
  SampledSpectrum r;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) r[i] = fresnel_conductor(cos_theta_i, eta[i], k[i]);
  return r;
}

}  // namespace candela
