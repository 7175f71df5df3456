#pragma once
// Caps TBB's parallelism for the lifetime of the returned object (a run's
// --threads); null (no cap) for threads <= 0.

#include <cstddef>
#include <memory>
#include <tbb/global_control.h>

namespace candela {

inline std::unique_ptr<tbb::global_control> thread_limit(int threads) {
  if (threads <= 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(threads));
}

}  // namespace candela
