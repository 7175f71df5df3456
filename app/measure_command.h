#pragma once
// `candela measure`: lux and nits at the scene's probes, with standard errors.

#include <CLI/CLI.hpp>

namespace candela {

void add_measure_command(CLI::App& app, int& exit_code);

}  // namespace candela
