#pragma once
// CIE 1931 colorimetry: tristimulus values of spectra, chromaticity, and the
// Monte Carlo estimator of XYZ from sampled wavelengths.

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

struct Xyz {
  double x = 0.0, y = 0.0, z = 0.0;
  friend Xyz operator+(const Xyz& a, const Xyz& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Xyz operator*(const Xyz& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
  friend Xyz operator/(const Xyz& a, double s) { return {a.x / s, a.y / s, a.z / s}; }
};

struct Chromaticity {
  double x = 0.0, y = 0.0;
};

// X = integral of s(lambda) x-bar(lambda) d lambda over the CMF range (and Y, Z
// alike), in s's unit times nm: no normalisation, no K_m (photometry/ adds it).
// Exact for tabulated spectra (see spectral_integration.h).
Xyz spectrum_to_xyz(const Spectrum& s);

// Colour of a reflectance under an illuminant, normalised so that a perfect
// white reflector has Y = 1.
Xyz reflectance_to_xyz(const Spectrum& reflectance, const Spectrum& illuminant);

// x = X / (X + Y + Z), y = Y / (X + Y + Z); (0, 0) for black.
Chromaticity chromaticity(const Xyz& xyz);
// The XYZ with chromaticity c and luminance-like component y_value.
Xyz xyz_from_chromaticity(const Chromaticity& c, double y_value);

// One-sample Monte Carlo estimate of spectrum_to_xyz from the values of a
// spectrum at sampled wavelengths: (1/N) sum_i cmf(lambda_i) v_i / pdf_i,
// over the wavelengths whose pdf is non-zero. Unbiased for any strategy.
Xyz estimate_xyz(const SampledSpectrum& values, const SampledWavelengths& lambda);

}  // namespace candela
