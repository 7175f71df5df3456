#pragma once
// A rendered image in absolute CIE 1931 XYZ, independent of the film that
// produced it, with an optional spectral layer.
//
// Units: Y is luminance in cd/m^2; X and Z are on the same scale (the
// tristimulus integrals of spectral radiance times K_m = 683 lm/W). The
// spectral layer holds spectral radiance in W m^-2 sr^-1 nm^-1, one value per
// bin (the bin's mean), bins given by their centre wavelengths in nm.
//
// Layout: row-major, row 0 at the top (the order of EXR and PNG scanlines).
// xyz_values() holds X, Y, Z interleaved per pixel; spectral_values() holds
// bin_count() values per pixel, so a pixel's spectrum is contiguous.
//
// Optionally, the standard error of each pixel's Y (cd/m^2): the error bar of
// a Monte Carlo estimate, one value per pixel.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "imaging/spectral_binning.h"
#include "spectral/colorimetry.h"

namespace candela {

class XyzImage {
 public:
  XyzImage() = default;  // empty, 0 x 0
  // Black image without a spectral layer. Throws std::invalid_argument unless
  // width, height >= 1 (and the size fits in memory arithmetic).
  XyzImage(int width, int height);
  // Black image with a spectral layer of the given bin centres (nm), which
  // must be finite, positive and strictly increasing; may be empty (no layer).
  XyzImage(int width, int height, std::vector<double> bin_centres_nm);
  // As above with the binning's centres; binning() then returns it.
  XyzImage(int width, int height, const SpectralBinning& binning);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  std::size_t pixel_count() const noexcept { return xyz_.size() / 3; }
  bool empty() const noexcept { return xyz_.empty(); }

  // Unchecked pixel access (0 <= x < width, 0 <= y < height).
  Xyz xyz(int x, int y) const noexcept;
  void set_xyz(int x, int y, const Xyz& value) noexcept;
  std::span<float> xyz_values() noexcept { return xyz_; }
  std::span<const float> xyz_values() const noexcept { return xyz_; }

  bool has_spectral() const noexcept { return !bin_centres_.empty(); }
  std::size_t bin_count() const noexcept { return bin_centres_.size(); }
  const std::vector<double>& bin_centres_nm() const noexcept { return bin_centres_; }
  // Set when the image was made from a uniform SpectralBinning.
  const std::optional<SpectralBinning>& binning() const noexcept { return binning_; }

  // The spectrum of one pixel, bin_count() values (empty without a layer).
  std::span<float> spectrum(int x, int y) noexcept;
  std::span<const float> spectrum(int x, int y) const noexcept;
  std::span<float> spectral_values() noexcept { return spectral_; }
  std::span<const float> spectral_values() const noexcept { return spectral_; }

  // The standard-error layer: absent until add_y_standard_error() (all 0).
  bool has_y_standard_error() const noexcept { return !y_error_.empty(); }
  void add_y_standard_error() { y_error_.assign(pixel_count(), 0.0f); }
  float y_standard_error(int x, int y) const noexcept { return y_error_[index(x, y)]; }
  void set_y_standard_error(int x, int y, float value) noexcept { y_error_[index(x, y)] = value; }
  std::span<const float> y_standard_error_values() const noexcept { return y_error_; }

 private:
  std::size_t index(int x, int y) const noexcept {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }

  int width_ = 0, height_ = 0;
  std::vector<float> xyz_;
  std::vector<double> bin_centres_;
  std::optional<SpectralBinning> binning_;
  std::vector<float> spectral_;
  std::vector<float> y_error_;
};

}  // namespace candela
