#pragma once
// Quadrature of spectra over wavelength.

#include "spectral/spectrum.h"

namespace candela {

// Integral of s over [lo_nm, hi_nm], in s's unit times nm. The interval is
// split at every breakpoint of s and into pieces of at most 1 nm, and each
// piece is integrated by 3-point Gauss-Legendre: exact for piecewise-linear
// spectra and for products of two of them (the CMFs times a tabulated
// spectrum), and accurate to ~1e-12 relative for smooth ones (Planck).
double integrate(const Spectrum& s, double lo_nm, double hi_nm);

// Integral of a(lambda) * b(lambda) over [lo_nm, hi_nm].
double integrate_product(const Spectrum& a, const Spectrum& b, double lo_nm, double hi_nm);

}  // namespace candela
