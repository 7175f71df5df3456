#pragma once
// Fresnel reflectance of a smooth interface for unpolarised light.
//
// Dielectric: eta is the index of the side opposite the normal ("inside")
// relative to the side the normal points to ("outside"); cos_theta_i is signed,
// > 0 when light arrives from outside and < 0 from inside (the interface is then
// seen with the relative index 1 / eta). Beyond the critical angle the
// reflectance is exactly 1 (total internal reflection).
//
// Conductor: the complex index eta + i k of the conductor relative to the
// outside (a non-absorbing dielectric); light always arrives from outside, so
// cos_theta_i is clamped to [0, 1].
//
// Both evaluate in double precision and return values in [0, 1].

#include "spectral/sampled_spectrum.h"

namespace candela {

float fresnel_dielectric(float cos_theta_i, float eta);
SampledSpectrum fresnel_dielectric(float cos_theta_i, const SampledSpectrum& eta);

float fresnel_conductor(float cos_theta_i, float eta, float k);
SampledSpectrum fresnel_conductor(float cos_theta_i, const SampledSpectrum& eta, const SampledSpectrum& k);

}  // namespace candela
