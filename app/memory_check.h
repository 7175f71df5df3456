#pragma once
// The check, before a render or a measurement starts, that its largest
// allocations fit in the memory the machine has available, so that a job too
// large fails at once with the estimate (exit 2) instead of being killed by
// the kernel hours later. The estimates come from the components themselves
// (Film::bytes_per_pixel, photon_map_bytes, SppmIntegrator::image_bytes_per_pixel).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace candela {

struct MemoryNeed {
  std::string what;    // "the film"
  std::uint64_t bytes = 0;
  std::string detail;  // how the figure is made, e.g. "8192x8192 pixels x 600 B (64 spectral bins)"
  std::string remedy;  // e.g. "--resolution or --spectral"
};

// MemAvailable from /proc/meminfo, else free physical pages (sysconf); nullopt when neither is known.
std::optional<std::uint64_t> available_memory_bytes();

// "37.2 GiB", "512 MiB".
std::string format_bytes(std::uint64_t bytes);

// Throws std::invalid_argument when the needs together exceed `available`, e.g.
//   this render needs 37.2 GiB: the film 37.2 GiB (8192x8192 pixels x 600 B: 25 spectral bins), but the machine
//   has 23.4 GiB available; lower --resolution or --spectral
// Does nothing when available is unknown.
void check_memory(const std::vector<MemoryNeed>& needs, std::optional<std::uint64_t> available, const std::string& job);

}  // namespace candela
