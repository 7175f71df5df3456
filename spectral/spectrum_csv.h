#pragma once
// Spectrum files: text with two columns per line, wavelength (nm) and value,
// separated by blanks, commas, semicolons or tabs. '#' starts a comment; blank
// lines are skipped; a first line that is not two numbers is taken as a
// header. The samples become a tabulated_spectrum (zero outside them).

#include <string>
#include <string_view>

#include "spectral/spectrum.h"

namespace candela {

// Throws std::invalid_argument whose message starts with "name:line: " (or
// "name: " for the file as a whole) and says what was expected.
Spectrum parse_spectrum_csv(std::string_view text, const std::string& name);
// The same from a file; name in messages is the path.
Spectrum read_spectrum_csv(const std::string& path);

}  // namespace candela
