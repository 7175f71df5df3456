#pragma once
// `candela info`: what a scene contains and what the renderer builds or skips for it.

#include <CLI/CLI.hpp>

namespace candela {

void add_info_command(CLI::App& app, int& exit_code);

}  // namespace candela
