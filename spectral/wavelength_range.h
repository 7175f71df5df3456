#pragma once
// The wavelength range Candela transports light over and the number of
// wavelengths each light path carries.

namespace candela {

// Every estimator integrates over [kLambdaMin, kLambdaMax] nm: the domain of the
// CIE 1931 colour-matching functions as tabulated (360-830 nm).
inline constexpr double kLambdaMin = 360.0;
inline constexpr double kLambdaMax = 830.0;

// Wavelengths carried by one path (hero wavelength plus companions).
inline constexpr int kSpectrumSamples = 4;

}  // namespace candela
