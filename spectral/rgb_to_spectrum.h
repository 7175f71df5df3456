#pragma once
// RGB -> spectrum upsampling after Jakob & Hanika 2019, "A Low-Dimensional
// Function Space for Efficient Spectral Upsampling" (Computer Graphics Forum
// 38(2)). A reflectance is modelled as
//
//   s(lambda) = S(c0 t^2 + c1 t + c2),   S(x) = 1/2 + x / (2 sqrt(1 + x^2)),
//
// with t the normalised wavelength t = (lambda - 595 nm) / 235 nm, which maps
// the CIE 1931 range 360-830 nm onto [-1, 1] (centred, so that the columns
// t^2, t, 1 of the fit's Jacobian are well conditioned). S maps the real line
// onto (0, 1), so every such spectrum is a valid reflectance, and three
// coefficients match the three components of a colour.
//
// The coefficients are found per colour by Levenberg-Marquardt iteration on
// the colour of the reflectance under CIE D65 (reflectance_to_xyz with
// cie_illuminant("D65"), white Y = 1) expressed in linear sRGB, with
// continuation from a grey of the same luminance towards the target for
// saturated colours. There is no precomputed table: each call solves afresh
// (~0.1 ms typically, ~1 ms at worst), so build spectra once per material,
// not per ray.
//
// Accuracy: non-grey colours of the sRGB cube are matched to 1e-7 per linear
// sRGB component. Greys are the constant v by design; their colour is then
// v (1.00025, 0.99997, 0.99959) because the tabulated D65 with the 1931 CMFs
// (x, y = 0.312744, 0.329041) is not exactly sRGB's white (0.3127, 0.3290).
// For the same reason colours within ~4e-4 of white lie outside what any
// reflectance <= 1 can produce; they get the closest fit found (error <= 4e-4).

#include "spectral/rgb_color_space.h"
#include "spectral/spectrum.h"

namespace candela {

// Centre and half-width of the normalised wavelength t used by the polynomial.
inline constexpr double kSigmoidCentreNm = 595.0;
inline constexpr double kSigmoidHalfWidthNm = 235.0;

struct SigmoidPolynomial {
  // Coefficients of c0 t^2 + c1 t + c2 in the normalised wavelength t (above).
  // c2 may be +-infinity (with c0 = c1 = 0) for the constants 1 and 0.
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;

  // s(lambda) in [0, 1]. Outside 360-830 nm the value at the nearer end of
  // that range is held (the fit knows nothing beyond it), so the function is
  // bounded by max_value() everywhere.
  double operator()(double nm) const;
  // The maximum of operator() over all wavelengths (attained in 360-830 nm).
  double max_value() const;
};

// The sigmoid-polynomial reflectance whose colour under D65, in linear sRGB,
// is rgb (components in [0, 1]; throws std::invalid_argument otherwise, like
// rgb_reflectance_spectrum). Greys r = g = b = v give c0 = c1 = 0, i.e. the
// constant v (exactly for black and white, to 1e-15 otherwise). Other colours
// are matched to 1e-7 in each
// component; should the iteration fail to get there, the best coefficients
// found are returned.
SigmoidPolynomial fit_sigmoid_polynomial(const Rgb& rgb);

// A reflectance in [0, 1] with the colour rgb (linear sRGB, each component in
// [0, 1]) under D65. Throws std::invalid_argument, naming the component and
// the expected range, for a component outside [0, 1] or not finite.
Spectrum rgb_reflectance_spectrum(const Rgb& rgb);

// For any non-negative finite rgb (components may exceed 1): with m the
// largest component, 2m * s(lambda) where s is fitted to rgb / (2m), whose
// components are at most 1/2 and so far from the [0, 1] limits that bound a
// reflectance (Jakob & Hanika, section on unbounded spectra). Its colour under
// D65 (reflectance_to_xyz) is rgb. Zero for black. Throws
// std::invalid_argument for a negative or non-finite component.
Spectrum rgb_unbounded_spectrum(const Rgb& rgb);

// An emission spectrum of colour rgb: rgb_unbounded_spectrum(rgb) times the
// CIE D65 illuminant, so that rgb (1, 1, 1) is exactly D65's shape. D65 is
// scaled so that spectrum_to_xyz of the result equals linear_srgb().to_xyz(rgb)
// (white has Y = 1, in spectrum_to_xyz's units; the colour is matched as for
// reflectances, greys being off by the D65 white-point offset described
// above, <= 4e-4 relative); beyond that the absolute
// scale is arbitrary: lights take theirs from photometric units elsewhere.
// Zero outside D65's table (300-830 nm). Same preconditions as
// rgb_unbounded_spectrum.
Spectrum rgb_illuminant_spectrum(const Rgb& rgb);

}  // namespace candela
