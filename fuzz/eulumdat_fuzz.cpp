// libFuzzer target: the EULUMDAT reader (lights/eulumdat_file.h) on arbitrary
// text, then the candela table it describes (expanded by symmetry and
// integrated to a flux). The only accepted failure is a PhotometricFileError.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lights/eulumdat_file.h"
#include "lights/photometric_file_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto ldt =
        candela::parse_eulumdat(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ldt");
    (void)ldt.luminaire_flux();
  } catch (const candela::PhotometricFileError&) {
  }
  return 0;
}
