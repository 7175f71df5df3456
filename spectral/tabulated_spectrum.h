#pragma once
// A spectrum given as samples (nm, value), interpolated linearly between them.

#include <vector>

#include "spectral/spectrum.h"

namespace candela {

enum class Extrapolation {
  zero,   // 0 outside the tabulated range (emission, measured data)
  clamp,  // the end values continue (reflectances given over the visible range only)
};

// Throws std::invalid_argument (with the reason) unless nm and values have the
// same length >= 2, every entry is finite, nm is strictly increasing and
// values are >= 0 when non_negative is set.
Spectrum tabulated_spectrum(std::vector<double> nm, std::vector<double> values,
                            Extrapolation extrapolation = Extrapolation::zero, bool non_negative = true);

// Samples on a regular grid: values[i] at start_nm + i * step_nm.
Spectrum regular_tabulated_spectrum(double start_nm, double step_nm, std::vector<double> values,
                                    Extrapolation extrapolation = Extrapolation::zero);

}  // namespace candela
