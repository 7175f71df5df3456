#pragma once
// The luminous efficacy constants: the only place K_m and K'_m are written.

namespace candela {

// Maximum luminous efficacy of photopic vision, lm/W (at 555 nm; SI definition of
// the candela fixes 683 lm/W at 540 THz, which V(lambda) normalised at 555 nm uses).
inline constexpr double kKm = 683.0;
// Maximum luminous efficacy of scotopic vision, lm/W (at 507 nm, CIE 1951).
inline constexpr double kKmScotopic = 1700.0;

}  // namespace candela
