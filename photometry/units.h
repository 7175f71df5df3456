#pragma once
// Photometric quantities as distinct types, so that a value always carries
// its unit: a function returning Illuminance cannot be mistaken for one
// returning Luminance.

namespace candela {

template <class Unit>
struct Quantity {
  double value = 0.0;
  static constexpr const char* symbol = Unit::symbol;
  friend constexpr bool operator==(const Quantity&, const Quantity&) = default;
};

namespace unit {
struct Lumen { static constexpr const char* symbol = "lm"; };
struct Candela { static constexpr const char* symbol = "cd"; };
struct Lux { static constexpr const char* symbol = "lx"; };
struct LumenPerSquareMetre { static constexpr const char* symbol = "lm/m2"; };
struct CandelaPerSquareMetre { static constexpr const char* symbol = "cd/m2"; };
struct LumenPerWatt { static constexpr const char* symbol = "lm/W"; };
}  // namespace unit

using LuminousFlux = Quantity<unit::Lumen>;                    // lm
using LuminousIntensity = Quantity<unit::Candela>;             // cd = lm/sr
using Illuminance = Quantity<unit::Lux>;                       // lx = lm/m^2 (arriving)
using LuminousExitance = Quantity<unit::LumenPerSquareMetre>;  // lm/m^2 (leaving)
using Luminance = Quantity<unit::CandelaPerSquareMetre>;       // cd/m^2 = nit
using LuminousEfficacy = Quantity<unit::LumenPerWatt>;         // lm/W

}  // namespace candela
