#pragma once
// The CIE standard observers: the 1931 2-degree colour-matching functions
// x-bar, y-bar, z-bar (y-bar is the photopic luminous efficiency V(lambda)) and
// the 1951 scotopic luminous efficiency V'(lambda). Tables from cie_data.cpp
// (provenance there), interpolated linearly, zero outside their range.

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

const Spectrum& cie_x_bar();
const Spectrum& cie_y_bar();
const Spectrum& cie_z_bar();
const Spectrum& photopic_v();   // V(lambda) = y-bar, peak 1 at 555 nm
const Spectrum& scotopic_v();   // V'(lambda), peak 1 at 507 nm, 380-780 nm

// Range of the 1931 tables (360-830 nm).
inline constexpr double kCieMinNm = 360.0;
inline constexpr double kCieMaxNm = 830.0;

// The three matching functions at sampled wavelengths (for estimators).
struct SampledXyzBar {
  SampledSpectrum x, y, z;
};
SampledXyzBar sample_xyz_bar(const SampledWavelengths& lambda);

}  // namespace candela
