#pragma once
// `candela converge`: error against run time. Runs each integrator asked for
// on one scene with a growing budget and writes, per checkpoint, every probe
// point's estimate against its reference (the probes' "reference" key), or,
// with --reference, the image's error against a deep reference render.

#include <CLI/CLI.hpp>

namespace candela {

void add_converge_command(CLI::App& app, int& exit_code);

}  // namespace candela
