#pragma once
// SI defining constants (exact since the 2019 redefinition of the SI) and the
// constants derived from them. The photometric constants K_m and K'_m live in
// photometry/photometric_constants.h.

#include <numbers>

namespace candela {

inline constexpr double kPlanck = 6.62607015e-34;        // h, J s
inline constexpr double kSpeedOfLight = 299792458.0;     // c, m/s
inline constexpr double kBoltzmann = 1.380649e-23;       // k_B, J/K

// Second radiation constant c2 = h c / k_B (m K).
inline constexpr double kSecondRadiationConstant = kPlanck * kSpeedOfLight / kBoltzmann;

// Stefan-Boltzmann constant sigma = 2 pi^5 k^4 / (15 h^3 c^2), W m^-2 K^-4.
inline constexpr double kStefanBoltzmann =
    2.0 * std::numbers::pi * std::numbers::pi * std::numbers::pi * std::numbers::pi * std::numbers::pi *
    kBoltzmann * kBoltzmann * kBoltzmann * kBoltzmann /
    (15.0 * kPlanck * kPlanck * kPlanck * kSpeedOfLight * kSpeedOfLight);

// Wien's displacement constant b = h c / (x k_B), x the root of (x - 5) e^x + 5 = 0.
inline constexpr double kWienRoot = 4.965114231744276303698759;
inline constexpr double kWienDisplacement = kSecondRadiationConstant / kWienRoot;  // m K

}  // namespace candela
