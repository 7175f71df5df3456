#include "app/cli.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "app/info_command.h"
#include "app/measure_command.h"
#include "app/merge_command.h"
#include "app/render_command.h"
#include "app/spectrum_command.h"
#include "candela/version.h"

namespace candela {

int run_cli(int argc, const char* const* argv) {
  CLI::App app{"Candela: a spectral, physically based renderer with real photometry", "candela"};
  app.set_version_flag("--version", std::string("candela ") + kVersion);
  app.require_subcommand(0, 1);
  int exit_code = 0;
  add_spectrum_command(app, exit_code);
  add_render_command(app, exit_code);
  add_info_command(app, exit_code);
  add_measure_command(app, exit_code);
  add_merge_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
  }
  return exit_code;
}

}  // namespace candela
