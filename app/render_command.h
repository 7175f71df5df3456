#pragma once
// `candela render`: a scene to an EXR in absolute units, and a display preview.

#include <CLI/CLI.hpp>

namespace candela {

void add_render_command(CLI::App& app, int& exit_code);

}  // namespace candela
