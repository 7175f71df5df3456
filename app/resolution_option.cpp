#include "app/resolution_option.h"

#include <cstdio>
#include <stdexcept>

namespace candela {

std::pair<int, int> parse_resolution_option(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0 ||
      w > 65536 || h > 65536)
    throw std::invalid_argument("--resolution: expected WIDTHxHEIGHT with whole numbers in 1..65536, got '" + text + "'");
  return {w, h};
}

}  // namespace candela
