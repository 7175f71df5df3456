#include "app/memory_check.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace candela {

std::optional<std::uint64_t> available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  const long pages = sysconf(_SC_AVPHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  return std::nullopt;
}

std::string format_bytes(std::uint64_t bytes) {
  const double b = static_cast<double>(bytes);
  char text[32];
  if (b >= 1024.0 * 1024 * 1024) std::snprintf(text, sizeof text, "%.1f GiB", b / (1024.0 * 1024 * 1024));
  else if (b >= 1024.0 * 1024) std::snprintf(text, sizeof text, "%.1f MiB", b / (1024.0 * 1024));
  else std::snprintf(text, sizeof text, "%.1f KiB", b / 1024.0);
  return text;
}

void check_memory(const std::vector<MemoryNeed>& needs, std::optional<std::uint64_t> available, const std::string& job) {
  if (!available) return;  // nothing to compare with: the job runs as before
  std::uint64_t total = 0;
  for (const auto& n : needs) total += n.bytes;
  if (total <= *available) return;
  std::ostringstream s;
  std::string remedies;
  s << job << " needs " << format_bytes(total) << ": ";
  int shown = 0;
  for (const auto& n : needs) {
    if (n.bytes == 0 || n.bytes < total / 10) continue;  // name what matters, not every small buffer
    s << (shown++ ? " and " : "") << n.what << " " << format_bytes(n.bytes) << " (" << n.detail << ")";
    if (!n.remedy.empty()) remedies += (remedies.empty() ? "" : " or ") + n.remedy;
  }
  s << ", but the machine has " << format_bytes(*available) << " available";
  if (!remedies.empty()) s << "; lower " << remedies;
  throw std::invalid_argument(s.str());
}

}  // namespace candela
