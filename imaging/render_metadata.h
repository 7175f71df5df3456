#pragma once
// What is known about how an image was rendered, stored with it: EXR header
// attributes (typed where OpenEXR has the type) and PNG text chunks.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace candela {

// Attribute names, shared by the EXR and PNG writers.
inline constexpr const char* kSamplesPerPixelKey = "candela.samplesPerPixel";      // EXR int
inline constexpr const char* kIntegratorKey = "candela.integrator";                // string
inline constexpr const char* kRenderTimeSecondsKey = "candela.renderTimeSeconds";  // EXR double
inline constexpr const char* kSeedKey = "candela.seed";  // string (decimal; 64-bit seeds fit no EXR int)
inline constexpr const char* kSceneFileKey = "candela.sceneFile";                  // string
inline constexpr const char* kSoftwareKey = "software";                            // string, "Candela <version>"

struct RenderMetadata {
  std::optional<int> samples_per_pixel;
  std::string integrator;  // empty: not written
  std::optional<double> render_time_seconds;
  std::optional<std::uint64_t> seed;
  std::string scene_file;  // empty: not written
  // Further string attributes, written under exactly these names. A name the
  // writer sets itself (above, the units, OpenEXR's own) is rejected.
  std::map<std::string, std::string> extra;

  // Every field that is set, as text under the names above, plus extra and
  // "software". Numbers in the shortest form that reads back exactly.
  // Throws std::invalid_argument for an empty extra name or one that clashes.
  std::map<std::string, std::string> to_strings() const;
};

// "Candela 0.1.0".
std::string software_name();

}  // namespace candela
