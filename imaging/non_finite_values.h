#pragma once
// No NaN or infinity leaves Candela in an output file: writers replace them
// by 0 and report how many they replaced.

#include <cstddef>
#include <span>

namespace candela {

// Replaces every NaN and +-infinity in values by 0; returns how many.
std::size_t replace_non_finite_with_zero(std::span<float> values) noexcept;

}  // namespace candela
