#pragma once
// Reads a PNG with libpng into 8-bit RGB (grey and palette images expanded,
// alpha dropped, 16-bit reduced to 8), with its text chunks.

#include <filesystem>
#include <map>
#include <string>

#include "imaging/rgb8_image.h"

namespace candela {

struct PngContents {
  Rgb8Image image;
  std::map<std::string, std::string> text;  // tEXt, zTXt and iTXt chunks
};

// Throws std::runtime_error naming the path if the file cannot be read.
PngContents read_png(const std::filesystem::path& path);

}  // namespace candela
