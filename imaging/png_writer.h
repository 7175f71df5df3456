#pragma once
// Writes an 8-bit RGB image (display code values, e.g. DisplayPipeline
// output) as a PNG with libpng, atomically (atomic_file.h): no half-written
// file ever appears under the final name.
//
// `text` becomes PNG text chunks (tEXt for ASCII values, uncompressed iTXt
// for other UTF-8). PNG keywords are 1 to 79 printable Latin-1 characters;
// RenderMetadata::to_strings() produces suitable ones. The pixels carry no
// colour tag: record which display they were encoded for in the text (e.g.
// "candela.display" / "candela.view").

#include <filesystem>
#include <map>
#include <string>

#include "imaging/rgb8_image.h"

namespace candela {

// Throws std::invalid_argument for an empty image or a bad keyword (before
// touching the file system), std::runtime_error naming the path if writing
// fails.
void write_png(const std::filesystem::path& path, const Rgb8Image& image,
               const std::map<std::string, std::string>& text = {});

}  // namespace candela
