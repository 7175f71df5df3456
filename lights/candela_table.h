#pragma once
// A luminaire's luminous intensity distribution I(C, gamma) in candela,
// tabulated in the C-gamma system of IES LM-63 type C and CIE 121 / EULUMDAT:
//
//   gamma  the angle from the luminaire's nadir: 0 straight down, 90 on the
//          horizon, 180 straight up (degrees);
//   C      the azimuth of the vertical half-plane through the direction,
//          counter-clockwise seen from above, C = 0 along the luminaire's
//          length axis (LM-63: X, the "length" dimension) and C = 90 along its
//          width (Y); see goniometric_light.h for how that frame is placed in
//          the scene.
//
// The table always covers every C: its planes run from C = 0 to C = 360
// (both present, the 360 plane a copy of the 0 plane), so interpolation wraps
// around. Measured files give fewer planes and a symmetry (CPlaneSymmetry);
// from_planes mirrors them into the full table.
//
// Interpolation is bilinear in (C, gamma) in degrees. Outside the measured
// gamma range (a downlight measured 0..90, an uplight 90..180) the intensity
// is zero. luminous_flux() integrates that interpolant over the sphere
// exactly: on each cell the interpolant is linear in C (so the C integral is
// the trapezoid rule) and linear in gamma, whose integral against sin(gamma)
// has the closed form used in cell_flux. So an isotropic table gives 4 pi I
// to rounding, and a table sampled from a smooth distribution carries only the
// interpolation error of linear interpolation (e.g. I0 cos(gamma) on a grid of
// step h: a relative deficit h^2 / 12).

#include <cstddef>
#include <vector>

namespace candela {

// How the measured C-planes stand for the whole distribution.
enum class CPlaneSymmetry {
  rotational,      // one plane for all C (LM-63: single horizontal angle 0; EULUMDAT Isym 1)
  quadrant,        // C 0..90 given; mirrored about the C0-C180 and C90-C270 planes (Isym 4)
  plane_c0_c180,   // C 0..180 given; I(C) = I(360 - C) (Isym 2)
  plane_c90_c270,  // one half either side of the C90-C270 plane given
                   // (LM-63: 90..270; EULUMDAT Isym 3: 270..360..90); I(C) = I(180 - C)
  none,            // all C given: 0..360 (LM-63, the 360 plane repeating 0) or 0..<360 (EULUMDAT)
};

const char* to_string(CPlaneSymmetry symmetry);

class CandelaTable {
 public:
  // The full table: c_deg strictly increasing from 0 to 360 (first and last
  // exactly), gamma_deg strictly increasing within [0, 180], at least two of
  // each, and candela[i * gamma_deg.size() + j] the finite, non-negative
  // intensity (cd) in plane i at angle j. Throws std::invalid_argument otherwise.
  CandelaTable(std::vector<double> c_deg, std::vector<double> gamma_deg, std::vector<double> candela);

  // The full table from measured planes (c_deg in any order the symmetry
  // allows, each angle taken modulo 360; candela plane-major as above), by
  // mirroring them per symmetry. Throws std::invalid_argument when the planes
  // do not cover what the symmetry needs (e.g. quadrant planes not spanning
  // exactly 0..90, or no C = 0 plane for none).
  static CandelaTable from_planes(CPlaneSymmetry symmetry, const std::vector<double>& c_deg,
                                  std::vector<double> gamma_deg, const std::vector<double>& candela);

  // Bilinear intensity (cd) at any C (wrapped to [0, 360)) and gamma; zero
  // for gamma outside [gamma_angles().front(), gamma_angles().back()].
  double intensity(double c_deg, double gamma_deg) const;

  // Exact integral (lm) of the interpolant over cell (i, j): C between planes
  // i and i+1, gamma between angles j and j+1.
  double cell_flux(std::size_t i, std::size_t j) const;
  // The luminaire's luminous flux: the sum of the cells (lm).
  double luminous_flux() const { return flux_; }
  double max_intensity() const;

  CandelaTable scaled(double factor) const;  // factor >= 0

  const std::vector<double>& c_angles() const { return c_; }
  const std::vector<double>& gamma_angles() const { return gamma_; }
  double value(std::size_t i, std::size_t j) const { return cd_[i * gamma_.size() + j]; }

 private:
  std::vector<double> c_, gamma_, cd_;
  double flux_ = 0.0;
};

}  // namespace candela
