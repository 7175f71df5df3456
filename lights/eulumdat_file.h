#pragma once
// EULUMDAT photometric data files (.ldt; Stockmar 1990, EULUMDAT/2 1998): a
// fixed sequence of lines, one field each:
//
//    1 company / databank / version       14 luminaire width b (mm; 0: circular)
//    2 Ityp: type indicator 0..3          15 luminaire height (mm)
//    3 Isym: symmetry indicator 0..4      16-17 luminous area length/diameter, width (mm)
//    4 Mc: number of C-planes in 0..360   18-21 luminous area heights at C0, C90, C180, C270 (mm)
//    5 Dc: C-plane spacing (0: uneven)    22 DFF downward flux fraction (%)
//    6 Ng: intensities per C-plane        23 LORL light output ratio (%)
//    7 Dg: gamma spacing (0: uneven)      24 conversion factor for the intensities
//    8 measurement report number          25 tilt during measurement (degrees)
//    9 luminaire name                     26 n: number of standard lamp sets
//   10 luminaire number                   26a-f: n lines each of: number of lamps (negative:
//   11 file name                                 absolute photometry), lamp type, total lamp
//   12 date / user                                flux (lm), colour, colour rendering, watts
//   13 luminaire length/diameter (mm)      27 ten direct ratios (room indices 0.6..5)
//   then Mc C-angles, Ng gamma angles, and the intensities (cd per 1000 lm of lamp
//   flux) of the stored C-planes Mc1..Mc2, each plane's Ng values in gamma order:
//
//     Isym 0  no symmetry                      planes 1..Mc            (C 0..360-Dc)
//     Isym 1  about the vertical axis          plane 1                 (C 0)
//     Isym 2  symmetric to the C0-C180 plane   planes 1..Mc/2+1        (C 0..180)
//     Isym 3  symmetric to the C90-C270 plane  planes 3Mc/4+1..Mc/4+1  (C 270..360..90)
//     Isym 4  symmetric to both                planes 1..Mc/4+1        (C 0..90)
//
// Lines 1-27 are read one field per line. From the C-angles on, values are
// read as blank-separated numbers however they are spread over lines (one per
// line in conforming files). Numbers may use a decimal comma.
//
// Intensities in candela: value x (total flux of lamp set 1) / 1000 x the
// conversion factor. The lamp lumens reported are lamp set 1's total flux
// (for absolute photometry, a negative number of lamps, that field is the
// luminaire's flux and no lamp lumens are reported); the luminaire flux is
// computed by integrating the table over the sphere. The angles use the same
// C-gamma system as IES type C (candela_table.h).
//
// Every error is a PhotometricFileError naming the file, the line and what
// was expected there.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lights/candela_table.h"

namespace candela {

struct EulumdatLampSet {
  int lamp_count = 1;  // negative: absolute photometry
  std::string type;
  double total_flux = 0.0;  // lm
  std::string colour;       // colour appearance / temperature, as written
  std::string colour_rendering;
  double watts = 0.0;  // including ballast
};

struct EulumdatFile {
  std::string file_name;  // as opened (error messages); file_name_field is line 11

  std::string company;
  int type_indicator = 1;      // Ityp
  int symmetry_indicator = 0;  // Isym
  int c_plane_count = 0;       // Mc
  double c_plane_spacing = 0.0;
  int gamma_count = 0;  // Ng
  double gamma_spacing = 0.0;
  std::string report_number, luminaire_name, luminaire_number, file_name_field, date_user;
  double luminaire_length = 0.0, luminaire_width = 0.0, luminaire_height = 0.0;  // mm
  double luminous_length = 0.0, luminous_width = 0.0;                            // mm
  std::array<double, 4> luminous_height{};  // mm, at C0, C90, C180, C270
  double downward_flux_fraction = 0.0;      // %
  double light_output_ratio = 0.0;          // %
  double conversion_factor = 1.0;
  double tilt = 0.0;  // degrees
  std::vector<EulumdatLampSet> lamp_sets;
  std::array<double, 10> direct_ratios{};

  std::vector<double> c_angles;      // all Mc, as listed
  std::vector<double> gamma_angles;  // Ng
  std::vector<double> intensities;   // cd/klm of the stored planes Mc1..Mc2, plane-major

  bool absolute_photometry() const { return lamp_sets.front().lamp_count < 0; }
  // Lamp set 1's total flux, lm; nullopt for absolute photometry.
  std::optional<double> lamp_lumens() const;
  // cd per stored value: set-1 flux / 1000 x conversion factor.
  double candela_scale() const;
  CPlaneSymmetry symmetry() const;
  // The stored planes' C-angles (Mc1..Mc2, wrapping past 360 for Isym 3).
  std::vector<double> stored_c_angles() const;
  // The full table in candela, expanded by symmetry.
  CandelaTable table() const;
  double luminaire_flux() const { return table().luminous_flux(); }
};

// file_name is used in error messages only.
EulumdatFile parse_eulumdat(std::string_view text, std::string file_name);
EulumdatFile read_eulumdat_file(const std::filesystem::path& path);

}  // namespace candela
