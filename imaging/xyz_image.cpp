#include "imaging/xyz_image.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace candela {
namespace {

void check_size(int width, int height, std::size_t values_per_pixel) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("XyzImage: size must be at least 1 x 1, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  const std::size_t limit = std::numeric_limits<std::ptrdiff_t>::max() / sizeof(float);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (values_per_pixel > 0 && pixels > limit / values_per_pixel)
    throw std::invalid_argument("XyzImage: " + std::to_string(width) + " x " + std::to_string(height) +
                                " x " + std::to_string(values_per_pixel) + " values is too large");
}

void check_centres(const std::vector<double>& centres) {
  for (std::size_t i = 0; i < centres.size(); ++i) {
    if (!std::isfinite(centres[i]) || centres[i] <= 0.0)
      throw std::invalid_argument("XyzImage: bin centre " + std::to_string(i) +
                                  " is not a positive finite wavelength");
    if (i > 0 && !(centres[i] > centres[i - 1]))
      throw std::invalid_argument("XyzImage: bin centres must be strictly increasing (bin " +
                                  std::to_string(i) + ")");
  }
}

}  // namespace

XyzImage::XyzImage(int width, int height) : XyzImage(width, height, std::vector<double>{}) {}

XyzImage::XyzImage(int width, int height, std::vector<double> bin_centres_nm)
    : width_(width), height_(height), bin_centres_(std::move(bin_centres_nm)) {
  check_size(width, height, 3 + bin_centres_.size());
  check_centres(bin_centres_);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  xyz_.assign(pixels * 3, 0.0f);
  spectral_.assign(pixels * bin_centres_.size(), 0.0f);
}

XyzImage::XyzImage(int width, int height, const SpectralBinning& binning)
    : XyzImage(width, height, binning.centres_nm()) {
  binning_ = binning;
}

Xyz XyzImage::xyz(int x, int y) const noexcept {
  const float* p = xyz_.data() + 3 * index(x, y);
  return {p[0], p[1], p[2]};
}

void XyzImage::set_xyz(int x, int y, const Xyz& value) noexcept {
  float* p = xyz_.data() + 3 * index(x, y);
  p[0] = static_cast<float>(value.x);
  p[1] = static_cast<float>(value.y);
  p[2] = static_cast<float>(value.z);
}

std::span<float> XyzImage::spectrum(int x, int y) noexcept {
  const std::size_t n = bin_centres_.size();
  return std::span<float>(spectral_).subspan(index(x, y) * n, n);
}

std::span<const float> XyzImage::spectrum(int x, int y) const noexcept {
  const std::size_t n = bin_centres_.size();
  return std::span<const float>(spectral_).subspan(index(x, y) * n, n);
}

}  // namespace candela
