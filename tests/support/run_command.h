#pragma once
// Runs the built candela binary (path from $CANDELA_BINARY, set by CTest) and
// captures its standard output and exit code.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace candela::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout (stderr is merged when merge_stderr)
};

inline std::string candela_binary() {
  const char* b = std::getenv("CANDELA_BINARY");
  return b ? b : "candela";
}

inline CommandResult run_candela(const std::string& args, bool merge_stderr = false) {
  const std::string cmd = candela_binary() + " " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace candela::test
