#pragma once
// Finding and inspecting the OpenColorIO config a DisplayPipeline uses.
//
// Candela ships its own config, imaging/ocio/candela.ocio (built-in
// transforms only, no LUT files). resolve_ocio_config() picks, in order:
//   1. an explicit path, if one is given;
//   2. the file named by the OCIO environment variable, if set and non-empty;
//   3. <directory of the running executable>/ocio/candela.ocio (the build
//      copies the config there, next to the candela binary);
//   4. <directory of the running executable>/../share/candela/ocio/candela.ocio;
//   5. the config in the source tree, whose path is compiled in.

#include <filesystem>
#include <string>
#include <vector>

namespace candela {

// The source-tree config (item 5 above).
std::filesystem::path bundled_ocio_config_path();

// Throws std::runtime_error if an explicit path does not exist, or if none of
// items 2-5 exists (naming what was tried).
std::filesystem::path resolve_ocio_config(const std::filesystem::path& explicit_path = {});

struct OcioDisplayInfo {
  std::string name;
  std::vector<std::string> views;
};

struct OcioConfigInfo {
  std::filesystem::path path;
  std::string name;
  std::string default_display;
  std::vector<OcioDisplayInfo> displays;  // the active displays and views, in config order
  std::vector<std::string> color_spaces;  // scene- and display-referred
  std::vector<std::string> view_transforms;
};

// Loads the config with OpenColorIO and runs Config::validate(); throws
// std::runtime_error naming the path and OCIO's complaint if either fails.
OcioConfigInfo inspect_ocio_config(const std::filesystem::path& path);

}  // namespace candela
