#include "imaging/exr_spectral_layout.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <system_error>

namespace candela {

std::string spectral_channel_name(double wavelength_nm) {
  char buf[128];
  const auto r = std::to_chars(buf, buf + sizeof buf, wavelength_nm, std::chars_format::fixed, 6);
  if (r.ec != std::errc()) throw std::invalid_argument("spectral_channel_name: wavelength out of range");
  std::replace(buf, r.ptr, '.', ',');
  return "S0." + std::string(buf, r.ptr) + "nm";
}

std::optional<double> spectral_channel_wavelength_nm(std::string_view name) {
  constexpr std::string_view prefix = "S0.", suffix = "nm";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix))
    return std::nullopt;
  std::string number(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()));
  std::replace(number.begin(), number.end(), ',', '.');
  double value = 0.0;
  const auto r = std::from_chars(number.data(), number.data() + number.size(), value);
  if (r.ec != std::errc() || r.ptr != number.data() + number.size()) return std::nullopt;
  return value;
}

}  // namespace candela
