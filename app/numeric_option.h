#pragma once
// CLI11 validators for the numeric options of every subcommand. Each checks
// the text as typed, before CLI11 converts it, so that 0, -1, nan, inf, 1e30,
// 99999999999999999999 or "abc" end in one short line, e.g.
//   --spp: must be an integer in [1, 16777216] (got 0)
// and never in a conversion CLI11 would get wrong or a 300-digit bound.

#include <CLI/CLI.hpp>
#include <cstdint>

namespace candela {

// A whole number (decimal digits, optional sign) in [lo, hi].
CLI::Validator integer_in(std::int64_t lo, std::int64_t hi);
// A whole number in [lo, hi] for an unsigned 64-bit option.
CLI::Validator unsigned_in(std::uint64_t lo, std::uint64_t hi);
// A finite number in [lo, hi], or in (lo, hi] when lo_exclusive.
CLI::Validator number_in(double lo, double hi, bool lo_exclusive = false);

}  // namespace candela
