#pragma once
// How absolute luminances are scaled into the OCIO config's scene reference
// before a DisplayPipeline shows them.
//
// The scale multiplies X, Y and Z (cd/m^2). Reference: at EV 0 the scale is
// 1/100, i.e. 100 cd/m^2 becomes 1.0 -- display reference white on the SDR
// displays (whose nominal white is 100 cd/m^2), and 100 cd/m^2 on the
// Rec.2100-PQ display, whose OCIO built-in takes 1.0 as 100 cd/m^2: with EV 0
// the PQ "Standard" view shows the scene at its true luminance. Each +1 EV
// doubles the scale.
//
// Automatic exposure (the default): the scale that maps the log-average
// (geometric mean) luminance of the image to 0.18, mid grey:
//   scale = 0.18 / exp(mean over pixels of ln Y),
// the mean taken over the pixels whose Y is finite and > 0 (black and
// invalid pixels carry no log and are left out). An image with no such pixel
// gets the EV 0 scale.

#include <string>
#include <string_view>

#include "imaging/xyz_image.h"

namespace candela {

class Exposure {
 public:
  static constexpr double kMiddleGrey = 0.18;
  static constexpr double kReferenceLuminance = 100.0;  // cd/m^2 that EV 0 maps to 1.0

  Exposure() = default;  // automatic
  static Exposure automatic() { return Exposure(); }
  // Finite ev; throws std::invalid_argument otherwise.
  static Exposure manual(double ev);
  // "auto" or a number of stops such as "0", "+1.5", "-2". Throws
  // std::invalid_argument naming the text.
  static Exposure parse(std::string_view text);

  bool is_automatic() const noexcept { return automatic_; }
  double ev() const noexcept { return ev_; }  // 0 when automatic

  // The factor applied to the image's XYZ values.
  double scale_for(const XyzImage& image) const;
  // The EV whose manual scale equals `scale`: log2(scale * 100).
  static double ev_of_scale(double scale);
  static double scale_of_ev(double ev);

  std::string to_string() const;  // "auto" or the EV

 private:
  bool automatic_ = true;
  double ev_ = 0.0;
};

// exp(mean ln Y) over the pixels with finite Y > 0; 0 if there are none.
double log_average_luminance(const XyzImage& image);

}  // namespace candela
