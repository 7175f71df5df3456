#pragma once
// Linear RGB colour spaces defined by their primaries and white point, and
// the conversions to and from CIE XYZ. Matrices are derived from the
// chromaticities (SMPTE RP 177), not typed in.

#include <string>

#include "spectral/colorimetry.h"

namespace candela {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
  double max_component() const { return r > g ? (r > b ? r : b) : (g > b ? g : b); }
  double min_component() const { return r < g ? (r < b ? r : b) : (g < b ? g : b); }
};

struct Matrix3 {
  double m[3][3]{};
  Xyz apply(double a, double b, double c) const {
    return {m[0][0] * a + m[0][1] * b + m[0][2] * c, m[1][0] * a + m[1][1] * b + m[1][2] * c,
            m[2][0] * a + m[2][1] * b + m[2][2] * c};
  }
  Matrix3 inverse() const;
};

class RgbColorSpace {
 public:
  RgbColorSpace(std::string name, Chromaticity r, Chromaticity g, Chromaticity b, Chromaticity white);

  Xyz to_xyz(const Rgb& rgb) const;   // white (1, 1, 1) -> Y = 1
  Rgb from_xyz(const Xyz& xyz) const;
  const Matrix3& rgb_to_xyz_matrix() const { return to_xyz_; }
  const Matrix3& xyz_to_rgb_matrix() const { return from_xyz_; }
  Chromaticity white() const { return white_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Chromaticity white_;
  Matrix3 to_xyz_, from_xyz_;
};

// ITU-R BT.709 primaries (identical to sRGB's) with the D65 white point
// (x, y) = (0.3127, 0.3290) of BT.709 / IEC 61966-2-1.
const RgbColorSpace& linear_srgb();

}  // namespace candela
