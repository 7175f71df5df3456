#pragma once
// `candela merge`: combines the parts of a split run (render --part k/N or
// measure --part k/N) into the result of the whole run (imaging/exr_merge.h,
// app/measure_part.h).

#include <CLI/CLI.hpp>

namespace candela {

void add_merge_command(CLI::App& app, int& exit_code);

}  // namespace candela
