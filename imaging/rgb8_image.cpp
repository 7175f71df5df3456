#include "imaging/rgb8_image.h"

#include <stdexcept>
#include <string>

namespace candela {

Rgb8Image::Rgb8Image(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1)
    throw std::invalid_argument("Rgb8Image: size must be at least 1 x 1, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  data_.assign(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

std::array<std::uint8_t, 3> Rgb8Image::pixel(int x, int y) const noexcept {
  const std::uint8_t* p = data_.data() + offset(x, y);
  return {p[0], p[1], p[2]};
}

void Rgb8Image::set_pixel(int x, int y, std::array<std::uint8_t, 3> rgb) noexcept {
  std::uint8_t* p = data_.data() + offset(x, y);
  p[0] = rgb[0];
  p[1] = rgb[1];
  p[2] = rgb[2];
}

}  // namespace candela
