#pragma once
// Planck's law for the spectral radiance of a black body.

#include "spectral/spectrum.h"

namespace candela {

// Spectral radiance of a black body at temperature kelvin, W m^-2 sr^-1 nm^-1.
// Finite and non-negative for every T > 0 and wavelength > 0: evaluated in a
// form that neither overflows nor cancels (e^-x / (1 - e^-x) with expm1).
double planck_radiance(double lambda_nm, double kelvin);

// Wavelength of the radiance maximum (Wien's displacement law), nm.
double wien_peak_nm(double kelvin);

// Radiance integrated over all wavelengths, sigma T^4 / pi, W m^-2 sr^-1.
double blackbody_total_radiance(double kelvin);

// The spectrum of planck_radiance. Throws std::invalid_argument unless kelvin > 0 and finite.
Spectrum blackbody_spectrum(double kelvin);

// The same shape scaled to a maximum of 1 (at the Wien peak).
Spectrum normalized_blackbody_spectrum(double kelvin);

}  // namespace candela
