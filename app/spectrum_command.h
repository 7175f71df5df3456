#pragma once
// `candela spectrum`: the photometric and colorimetric facts of one spectrum.

#include <CLI/CLI.hpp>

namespace candela {

// Registers the subcommand on app; the returned flag tells whether it ran.
void add_spectrum_command(CLI::App& app, int& exit_code);

}  // namespace candela
