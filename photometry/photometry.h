#pragma once
// Photometric quantities of spectral radiometric ones, and the inverse: the
// scale that gives a spectral shape a requested photometric value.
//
// For every pair the integral is the same, K * integral V(lambda) S(lambda)
// d lambda with S per nm; what differs is the radiometric quantity S is the
// density of, and so the photometric unit:
//   spectral radiant flux   W/nm           -> luminous flux      lm
//   spectral intensity      W/(sr nm)      -> luminous intensity cd
//   spectral irradiance     W/(m^2 nm)     -> illuminance        lx
//   spectral exitance       W/(m^2 nm)     -> luminous exitance  lm/m^2
//   spectral radiance       W/(m^2 sr nm)  -> luminance          cd/m^2

#include "photometry/units.h"
#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

enum class Vision {
  photopic,  // V(lambda), K_m = 683 lm/W
  scotopic,  // V'(lambda), K'_m = 1700 lm/W
};

double max_luminous_efficacy(Vision vision);           // K_m or K'_m, lm/W
const Spectrum& luminous_efficiency(Vision vision);    // V or V'

// K * integral V S d lambda over the range of V (the unit follows S).
double photometric_integral(const Spectrum& spectral_density, Vision vision = Vision::photopic);

LuminousFlux luminous_flux(const Spectrum& spectral_flux_w_per_nm, Vision vision = Vision::photopic);
LuminousIntensity luminous_intensity(const Spectrum& spectral_intensity, Vision vision = Vision::photopic);
Illuminance illuminance(const Spectrum& spectral_irradiance, Vision vision = Vision::photopic);
LuminousExitance luminous_exitance(const Spectrum& spectral_exitance, Vision vision = Vision::photopic);
Luminance luminance(const Spectrum& spectral_radiance, Vision vision = Vision::photopic);

// Luminous efficacy of radiation: lumens per radiant watt, the radiant power
// taken as the integral of s over [lo_nm, hi_nm] (which must contain V's range
// for the figure to be meaningful).
LuminousEfficacy luminous_efficacy(const Spectrum& s, double lo_nm, double hi_nm, Vision vision = Vision::photopic);

// Luminous efficacy of a black body at kelvin, with the radiant power over all
// wavelengths (Stefan-Boltzmann).
LuminousEfficacy blackbody_luminous_efficacy(double kelvin, Vision vision = Vision::photopic);

// The spectrum k * shape with K integral V (k shape) d lambda == target (in the
// photometric unit matching what the result is a density of: cd for a spectral
// intensity, cd/m^2 for a spectral radiance, ...). A shape of zero luminous
// content with a non-zero target throws std::invalid_argument.
Spectrum scale_to_photometric(const Spectrum& shape, double target, Vision vision = Vision::photopic);
// The factor k alone.
double photometric_scale(const Spectrum& shape, double target, Vision vision = Vision::photopic);

// Monte Carlo estimate of photometric_integral from spectral samples: the
// per-path conversion of radiance to luminance (cd/m^2), irradiance to lux...
double estimate_photometric(const SampledSpectrum& values, const SampledWavelengths& lambda,
                            Vision vision = Vision::photopic);

}  // namespace candela
