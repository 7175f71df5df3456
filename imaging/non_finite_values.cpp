#include "imaging/non_finite_values.h"

#include <cmath>

namespace candela {

std::size_t replace_non_finite_with_zero(std::span<float> values) noexcept {
  std::size_t count = 0;
  for (float& v : values) {
    if (!std::isfinite(v)) {
      v = 0.0f;
      ++count;
    }
  }
  return count;
}

}  // namespace candela
