#pragma once
// Uniform wavelength bins for the spectral layer of an image, written as
// "start:end:step" in nanometres (e.g. "380:780:10").
//
// Convention: the bins tile [start, end) edge to edge. "380:780:10" is 40
// bins, [380, 390), [390, 400), ..., [770, 780), whose centres are 385, 395,
// ..., 775 nm. The centres are what the image stores and what the EXR channel
// names carry.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace candela {

class SpectralBinning {
 public:
  // Largest number of bins accepted (a 0.1 nm grid over 300..1300 nm).
  static constexpr std::size_t kMaxBins = 10000;

  // Throws std::invalid_argument unless 0 < start < end, step > 0, all
  // finite, and (end - start) / step is a whole number of bins (<= kMaxBins).
  SpectralBinning(double start_nm, double end_nm, double step_nm);

  // Parses "start:end:step" (decimal numbers, nm). Throws std::invalid_argument
  // naming the text and what is wrong with it.
  static SpectralBinning parse(std::string_view text);

  double start_nm() const noexcept { return start_; }
  double end_nm() const noexcept { return end_; }
  double step_nm() const noexcept { return step_; }
  std::size_t bin_count() const noexcept { return count_; }

  // Bin i spans [lower_edge_nm(i), upper_edge_nm(i)); i < bin_count().
  double lower_edge_nm(std::size_t i) const noexcept;
  double upper_edge_nm(std::size_t i) const noexcept;
  double centre_nm(std::size_t i) const noexcept;

  std::vector<double> centres_nm() const;
  // bin_count() + 1 edges, from start to end.
  std::vector<double> edges_nm() const;

  // The bin holding a wavelength, or nullopt outside [start, end).
  std::optional<std::size_t> bin_of(double wavelength_nm) const noexcept;

  // "start:end:step" in the shortest form that parses back to the same value.
  std::string to_string() const;

  friend bool operator==(const SpectralBinning&, const SpectralBinning&) = default;

 private:
  double start_, end_, step_;
  std::size_t count_;
};

}  // namespace candela
