#pragma once
// A channel written beside an image's own (exr_writer.h): per-pixel values
// that are no part of XyzImage, such as a split run's sample counts and
// second moments (channels "samples", UINT, and "m2.Y", FLOAT).

#include <cstdint>
#include <string>
#include <vector>

namespace candela {

struct ExrExtraChannel {
  std::string name;
  // Exactly one of these holds width * height values, row-major, top row first.
  std::vector<float> float_values;        // written as FLOAT
  std::vector<std::uint32_t> uint_values;  // written as UINT
};

// The channels a split run's part adds (integrators/sample_range.h).
inline constexpr const char* kSamplesChannel = "samples";  // UINT: the pixel's sample count
inline constexpr const char* kYSecondMomentChannel = "m2.Y";  // FLOAT: sum of (Y_i - mean Y)^2, (cd/m^2)^2

}  // namespace candela
