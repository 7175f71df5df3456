// libFuzzer target: spectrum files (spectral/spectrum_csv.h, the CLI's
// file:PATH spectra) on arbitrary text, then the spectrum's domain and a few
// evaluations. The only accepted failure is std::invalid_argument.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "spectral/spectrum_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto s = candela::parse_spectrum_csv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    const auto d = s.domain();
    if (d.bounded()) (void)s(0.5 * (d.lo + d.hi));
    (void)s(555.0);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
