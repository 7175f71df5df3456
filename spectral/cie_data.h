#pragma once
// Raw CIE tables (generated into cie_data.cpp by tools/generate_cie_data.py
// from Debian's colord-data and spectral/data/; provenance and checksums are
// recorded there). Use cie_observer.h and cie_illuminants.h rather than these.

#include <cstddef>
#include <span>

namespace candela::cie_data {

struct RegularTable {
  double start_nm;
  double step_nm;
  const double* values;
  std::size_t size;
  std::span<const double> span() const { return {values, size}; }
};

struct NamedTable {
  const char* name;
  RegularTable table;
};

const RegularTable& cie1931_x();        // x-bar, 360-830 nm, 5 nm
const RegularTable& cie1931_y();        // y-bar = V(lambda)
const RegularTable& cie1931_z();        // z-bar
const RegularTable& cie1951_scotopic(); // V'(lambda), 380-780 nm, 1 nm
std::span<const NamedTable> illuminants();  // A, B, C, D50, D55, D65, D93, F1-F12

}  // namespace candela::cie_data
