#include "app/cli.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "app/converge_command.h"
#include "app/info_command.h"
#include "app/measure_command.h"
#include "app/merge_command.h"
#include "app/render_command.h"
#include "app/spectrum_command.h"
#include "candela/version.h"

namespace candela {
namespace {

const char* const kExitCodesHelp =
    "Exit codes: 0 done; 1 runtime failure (e.g. a file cannot be written); 2 bad input (a scene, a photometric "
    "file, an option out of range, or a job needing more memory than the machine has); 130 or 143: stopped by "
    "SIGINT (Ctrl-C) or SIGTERM after writing what was computed (flagged stoppedEarly). A second signal exits at "
    "once with 128 + its number and writes nothing more (a file being written is first completed).";

}  // namespace

int run_cli(int argc, const char* const* argv) {
  CLI::App app{"Candela: a spectral, physically based renderer with real photometry", "candela"};
  app.set_version_flag("--version", std::string("candela ") + kVersion);
  app.require_subcommand(0, 1);
  app.footer(kExitCodesHelp);
  int exit_code = 0;
  add_spectrum_command(app, exit_code);
  add_render_command(app, exit_code);
  add_info_command(app, exit_code);
  add_measure_command(app, exit_code);
  add_merge_command(app, exit_code);
  add_converge_command(app, exit_code);
  for (CLI::App* sub : app.get_subcommands({}))
    sub->footer(sub->get_footer().empty() ? std::string(kExitCodesHelp) : sub->get_footer() + "\n\n" + kExitCodesHelp);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line naming the command and the option, e.g. "candela render: --spp: must be an integer in [1, 16777216]
    // (got '0')"; CLI11's own app.exit would add a second line.
    std::string who = "candela";
    for (const CLI::App* sub : app.get_subcommands()) who += " " + sub->get_name();
    std::cerr << who << ": " << e.what() << " (see --help)\n";
    return 2;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
  }
  return exit_code;
}

}  // namespace candela
