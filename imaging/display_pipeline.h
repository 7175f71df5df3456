#pragma once
// From an absolute XyzImage to display code values, through OpenColorIO.
//
// The image's XYZ (cd/m^2) is multiplied by the exposure scale (exposure.h:
// automatic by default, mapping the geometric mean luminance to 0.18; at EV 0
// 100 cd/m^2 becomes 1.0) and then goes through the OCIO processor from the
// config's scene colour space "CIE-XYZ-D65" to the chosen display and view.
// Everything after the scale -- tone mapping, gamut, transfer function -- is
// OCIO's; the 8-bit output is the processor's output clamped to [0, 1] and
// rounded to the nearest of 0..255.
//
// With Candela's config (imaging/ocio/candela.ocio):
//   displays  "sRGB", "Rec.1886/Rec.709", "Display P3"
//             views "Standard" (no tone mapping, display encoding only) and
//             "ACES 1.0 SDR" (ACES 1.0 Output Transform, SDR video 100 cd/m^2;
//             on Display P3 the ACES 1.1 P3-limited variant)
//   display   "Rec.2100-PQ"
//             views "Standard" (1.0 = 100 cd/m^2, so EV 0 shows absolute
//             luminance) and "ACES 1.1 HDR 1000 nits"
//
// Non-finite input values are replaced by 0 and counted. A DisplayPipeline is
// immutable once built; encode() and render() may run concurrently.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "imaging/exposure.h"
#include "imaging/rgb8_image.h"
#include "imaging/xyz_image.h"

namespace candela {

struct DisplayEncoding {
  int width = 0, height = 0;
  // Display code values, R, G, B interleaved, row-major; nominally [0, 1],
  // not clamped (finite always).
  std::vector<float> rgb;
  double exposure_scale = 0.0;  // what X, Y, Z (cd/m^2) were multiplied by
  double exposure_ev = 0.0;     // the same as EV: Exposure::ev_of_scale(exposure_scale)
  // Input values that were NaN or infinite (plus any non-finite processor
  // output), replaced by 0.
  std::size_t non_finite_values = 0;
};

struct DisplayOutput {
  Rgb8Image image;
  double exposure_scale = 0.0;
  double exposure_ev = 0.0;
  std::size_t non_finite_values = 0;
};

class DisplayPipeline {
 public:
  // The colour space of the config that XyzImage values are taken to be in.
  static constexpr const char* kSceneColorSpace = "CIE-XYZ-D65";

  // config_path empty: resolve_ocio_config() (explicit path > $OCIO >
  // next to the binary > source tree). display empty: the config's default
  // display; view empty: that display's default view.
  // Throws std::invalid_argument, listing what is available, for an unknown
  // display or view; std::runtime_error if the config cannot be found,
  // loaded, validated, or lacks kSceneColorSpace.
  DisplayPipeline(const std::filesystem::path& config_path, const std::string& display, const std::string& view,
                  Exposure exposure = Exposure::automatic());

  const std::filesystem::path& config_path() const noexcept;
  const std::string& display() const noexcept;
  const std::string& view() const noexcept;
  const Exposure& exposure() const noexcept;

  // Throws std::invalid_argument for an empty image.
  DisplayEncoding encode(const XyzImage& image) const;
  DisplayOutput render(const XyzImage& image) const;  // encode, then 8-bit

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace candela
