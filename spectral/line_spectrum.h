#pragma once
// A spectral line: a Gaussian of given centre and full width at half maximum,
// normalised to unit integral, so that line_spectrum(nm, w) * P is a line of
// total power P (in whatever unit P carries).

#include "spectral/spectrum.h"

namespace candela {

// Throws std::invalid_argument unless centre_nm > 0 and fwhm_nm > 0, both finite.
Spectrum line_spectrum(double centre_nm, double fwhm_nm);

}  // namespace candela
