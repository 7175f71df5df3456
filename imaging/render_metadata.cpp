#include "imaging/render_metadata.h"

#include <charconv>
#include <stdexcept>

#include "candela/version.h"

namespace candela {

std::string software_name() { return std::string("Candela ") + kVersion; }

std::map<std::string, std::string> RenderMetadata::to_strings() const {
  std::map<std::string, std::string> out;
  out[kSoftwareKey] = software_name();
  if (samples_per_pixel) out[kSamplesPerPixelKey] = std::to_string(*samples_per_pixel);
  if (!integrator.empty()) out[kIntegratorKey] = integrator;
  if (render_time_seconds) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, *render_time_seconds);
    out[kRenderTimeSecondsKey] = std::string(buf, r.ptr);
  }
  if (seed) out[kSeedKey] = std::to_string(*seed);
  if (!scene_file.empty()) out[kSceneFileKey] = scene_file;
  for (const auto& [key, value] : extra) {
    if (key.empty()) throw std::invalid_argument("render metadata: empty attribute name");
    if (!out.emplace(key, value).second)
      throw std::invalid_argument("render metadata: extra attribute '" + key +
                                  "' clashes with one Candela writes itself");
  }
  return out;
}

}  // namespace candela
