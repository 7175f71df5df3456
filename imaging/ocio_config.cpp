#include "imaging/ocio_config.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "imaging/ocio_config_loader.h"

#ifndef CANDELA_OCIO_CONFIG
#error "CANDELA_OCIO_CONFIG (path of imaging/ocio/candela.ocio) must be defined by the build"
#endif

namespace candela {
namespace {

std::filesystem::path executable_directory() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

}  // namespace

std::filesystem::path bundled_ocio_config_path() { return CANDELA_OCIO_CONFIG; }

std::filesystem::path resolve_ocio_config(const std::filesystem::path& explicit_path) {
  if (!explicit_path.empty()) {
    if (!is_file(explicit_path))
      throw std::runtime_error("OpenColorIO config '" + explicit_path.string() + "' does not exist");
    return explicit_path;
  }
  if (const char* env = std::getenv("OCIO"); env != nullptr && *env != '\0') {
    if (!is_file(env))
      throw std::runtime_error(std::string("OpenColorIO config '") + env +
                               "' named by the OCIO environment variable does not exist");
    return env;
  }
  std::vector<std::filesystem::path> tried;
  if (const auto dir = executable_directory(); !dir.empty()) {
    tried.push_back(dir / "ocio" / "candela.ocio");
    tried.push_back(dir / ".." / "share" / "candela" / "ocio" / "candela.ocio");
  }
  tried.push_back(bundled_ocio_config_path());
  for (const auto& p : tried)
    if (is_file(p)) return p.lexically_normal();
  std::string list;
  for (const auto& p : tried) list += "\n  " + p.string();
  throw std::runtime_error("no OpenColorIO config found (set OCIO or pass a path); tried:" + list);
}

OCIO::ConstConfigRcPtr load_ocio_config(const std::filesystem::path& path) {
  try {
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
    config->validate();
    return config;
  } catch (const std::exception& e) {
    throw std::runtime_error("OpenColorIO config '" + path.string() + "': " + e.what());
  }
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "\"" : ", \"") + n + "\"";
  return out.empty() ? "(none)" : out;
}

std::vector<std::string> active_displays(const OCIO::Config& config) {
  std::vector<std::string> out;
  for (int i = 0; i < config.getNumDisplays(); ++i) out.emplace_back(config.getDisplay(i));
  return out;
}

std::vector<std::string> active_views(const OCIO::Config& config, const std::string& display) {
  std::vector<std::string> out;
  for (int i = 0; i < config.getNumViews(display.c_str()); ++i) out.emplace_back(config.getView(display.c_str(), i));
  return out;
}

OcioConfigInfo inspect_ocio_config(const std::filesystem::path& path) {
  const OCIO::ConstConfigRcPtr config = load_ocio_config(path);
  OcioConfigInfo info;
  info.path = path;
  info.name = config->getName();
  info.default_display = config->getDefaultDisplay();
  for (const auto& d : active_displays(*config)) info.displays.push_back({d, active_views(*config, d)});
  for (int i = 0; i < config->getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL); ++i)
    info.color_spaces.emplace_back(
        config->getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL, i));
  for (int i = 0; i < config->getNumViewTransforms(); ++i)
    info.view_transforms.emplace_back(config->getViewTransformNameByIndex(i));
  return info;
}

}  // namespace candela
