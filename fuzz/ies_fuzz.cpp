// libFuzzer target: the IES LM-63 reader (lights/ies_file.h) on arbitrary
// text, then the candela table it describes (expanded by symmetry and
// integrated to a flux), as a goniometric light would use it. The only
// accepted failure is a PhotometricFileError.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lights/ies_file.h"
#include "lights/photometric_file_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto ies = candela::parse_ies(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ies");
    (void)ies.luminaire_flux();
  } catch (const candela::PhotometricFileError&) {
  }
  return 0;
}
