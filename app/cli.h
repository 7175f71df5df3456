#pragma once
// The candela command line: every subcommand, driven from main() or a test.

namespace candela {

// Parses argv, runs the chosen subcommand and returns the process exit code
// (0 success, 2 bad input or usage).
int run_cli(int argc, const char* const* argv);

}  // namespace candela
