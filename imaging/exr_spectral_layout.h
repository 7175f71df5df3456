#pragma once
// The OpenEXR layout for spectral images of Fichet, Pacanowski & Wilkie,
// "An OpenEXR Layout for Spectral Images", JCGT 10(3), 2021: an emissive,
// unpolarised spectrum is one channel per wavelength named
// "S0.<wavelength>nm" -- Stokes component 0, the wavelength in fixed notation
// with six decimals and a comma as decimal separator (a dot is OpenEXR's
// layer separator), e.g. "S0.550,000000nm" -- and the header carries
// spectralLayoutVersion = "1.0" and emissiveUnits = "W.m^-2.sr^-1".

#include <optional>
#include <string>
#include <string_view>

namespace candela {

inline constexpr const char* kSpectralLayoutVersionAttribute = "spectralLayoutVersion";
inline constexpr const char* kSpectralLayoutVersion = "1.0";
inline constexpr const char* kEmissiveUnitsAttribute = "emissiveUnits";
// The unit string the layout defines for emissive spectra. The values are
// spectral radiance per nm; Candela states that in "candela.units.spectral".
inline constexpr const char* kEmissiveUnits = "W.m^-2.sr^-1";

// "S0.550,000000nm" for 550. Locale-independent.
std::string spectral_channel_name(double wavelength_nm);

// The wavelength of an "S0.<value>nm" channel name (comma or dot accepted as
// decimal separator), or nullopt for any other name.
std::optional<double> spectral_channel_wavelength_nm(std::string_view channel_name);

}  // namespace candela
