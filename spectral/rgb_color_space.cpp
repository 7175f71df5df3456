#include "spectral/rgb_color_space.h"

namespace candela {

Matrix3 Matrix3::inverse() const {
  const auto& a = m;
  const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  const double inv = 1.0 / det;
  Matrix3 r;
  r.m[0][0] = c00 * inv;
  r.m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv;
  r.m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv;
  r.m[1][0] = c01 * inv;
  r.m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv;
  r.m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv;
  r.m[2][0] = c02 * inv;
  r.m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * inv;
  r.m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv;
  return r;
}

RgbColorSpace::RgbColorSpace(std::string name, Chromaticity r, Chromaticity g, Chromaticity b,
                             Chromaticity white)
    : name_(std::move(name)), white_(white) {
  // Columns: the primaries' XYZ at Y = 1, then scaled so that RGB (1,1,1) maps to the white at Y = 1.
  const Xyz pr = xyz_from_chromaticity(r, 1.0), pg = xyz_from_chromaticity(g, 1.0),
            pb = xyz_from_chromaticity(b, 1.0);
  Matrix3 p;
  p.m[0][0] = pr.x, p.m[0][1] = pg.x, p.m[0][2] = pb.x;
  p.m[1][0] = pr.y, p.m[1][1] = pg.y, p.m[1][2] = pb.y;
  p.m[2][0] = pr.z, p.m[2][1] = pg.z, p.m[2][2] = pb.z;
  const Xyz w = xyz_from_chromaticity(white, 1.0);
  const Xyz s = p.inverse().apply(w.x, w.y, w.z);
  const double scale[3] = {s.x, s.y, s.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) to_xyz_.m[i][j] = p.m[i][j] * scale[j];
  from_xyz_ = to_xyz_.inverse();
}

Xyz RgbColorSpace::to_xyz(const Rgb& c) const { return to_xyz_.apply(c.r, c.g, c.b); }

Rgb RgbColorSpace::from_xyz(const Xyz& c) const {
  const Xyz v = from_xyz_.apply(c.x, c.y, c.z);
  return {v.x, v.y, v.z};
}

const RgbColorSpace& linear_srgb() {
  static const RgbColorSpace space("linear Rec.709 (sRGB primaries, D65)", {0.64, 0.33}, {0.30, 0.60},
                                   {0.15, 0.06}, {0.3127, 0.3290});
  return space;
}

}  // namespace candela
