#pragma once
// The --resolution WIDTHxHEIGHT option's text as a size.

#include <string>
#include <utility>

namespace candela {

// "640x360" -> {640, 360}; throws std::invalid_argument naming the option and the text.
std::pair<int, int> parse_resolution_option(const std::string& text);

}  // namespace candela
