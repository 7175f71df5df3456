#pragma once
// An 8-bit-per-channel RGB image of display code values, as a
// DisplayPipeline produces and write_png stores. Row-major, row 0 at the top,
// R, G, B interleaved.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace candela {

class Rgb8Image {
 public:
  Rgb8Image() = default;  // empty, 0 x 0
  // Black image; throws std::invalid_argument unless width, height >= 1.
  Rgb8Image(int width, int height);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  bool empty() const noexcept { return data_.empty(); }

  // Unchecked (0 <= x < width, 0 <= y < height).
  std::array<std::uint8_t, 3> pixel(int x, int y) const noexcept;
  void set_pixel(int x, int y, std::array<std::uint8_t, 3> rgb) noexcept;

  std::span<std::uint8_t> data() noexcept { return data_; }
  std::span<const std::uint8_t> data() const noexcept { return data_; }
  std::size_t row_bytes() const noexcept { return 3 * static_cast<std::size_t>(width_); }

 private:
  std::size_t offset(int x, int y) const noexcept {
    return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
  }

  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> data_;
};

}  // namespace candela
