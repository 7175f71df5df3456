#pragma once
// Reads every channel of a (single-part, flat) OpenEXR file as floats, and
// its header attributes as text: for tests and tools that check what
// write_exr produced.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace candela {

struct ExrChannels {
  int width = 0, height = 0;  // of the data window
  // Channel name -> width * height values, row-major, top row first.
  std::map<std::string, std::vector<float>> channels;
  // Channel name -> its pixel type in the file: "FLOAT", "HALF" or "UINT".
  std::map<std::string, std::string> pixel_types;
  // Attribute name -> value as text: string attributes verbatim, int, float
  // and double in decimal (shortest round-trip form); other types as
  // "<typeName>" (e.g. "<box2i>").
  std::map<std::string, std::string> attributes;
  // Attribute name -> OpenEXR type name ("string", "int", "double", ...).
  std::map<std::string, std::string> attribute_types;
};

// Throws std::runtime_error naming the path if the file cannot be read.
ExrChannels read_exr_channels(const std::filesystem::path& path);

}  // namespace candela
