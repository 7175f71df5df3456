#pragma once
// Converts colour triples between two colour spaces of an OpenColorIO config
// (e.g. "CIE-XYZ-D65" to "Linear Rec.709 (sRGB)" in Candela's config).
// Immutable once built; apply() may be called from several threads.

#include <array>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

namespace candela {

class OcioColorConversion {
 public:
  // config_path empty: resolve_ocio_config(). Throws std::invalid_argument
  // (listing the config's colour spaces) for an unknown name and
  // std::runtime_error if the config cannot be loaded.
  OcioColorConversion(const std::filesystem::path& config_path, const std::string& from, const std::string& to);

  // In place, 3 floats per pixel, interleaved; size must be a multiple of 3.
  void apply(std::span<float> triples) const;
  std::array<double, 3> apply(const std::array<double, 3>& triple) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace candela
