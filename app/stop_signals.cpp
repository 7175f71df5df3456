#include "app/stop_signals.h"

#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace candela {
namespace {

// The only process-wide mutable state (see the header for why): the flag the
// render loops poll, and a word with the first signal's number (bits 0-7), a
// second signal's number waiting for a write to end (bits 8-15), and a
// writing bit.
std::atomic<bool> g_stop{false};
std::atomic<unsigned> g_state{0};
constexpr unsigned kWriting = 1u << 16;
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<unsigned>::is_always_lock_free &&
                  std::atomic<long long>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

// When the first signal arrived (CLOCK_MONOTONIC, ns). The same signal again within kDuplicateNs is the same
// request delivered twice, not a second one: `timeout` (without --foreground) signals its child and then its
// own process group, which holds the child, and a kill of a process group does the same; on a loaded machine
// the two copies do not always merge into one pending signal. A person pressing Ctrl-C twice is slower.
std::atomic<long long> g_first_ns{0};
constexpr long long kDuplicateNs = 200'000'000;  // 0.2 s

long long monotonic_ns() {  // clock_gettime is async-signal-safe (POSIX)
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<long long>(t.tv_sec) * 1'000'000'000LL + t.tv_nsec;
}

extern "C" void on_stop_signal(int signal) {
  const unsigned sig = static_cast<unsigned>(signal) & 0xffu;
  unsigned s = g_state.load();
  for (;;) {
    if ((s & 0xffu) == 0) {  // the first signal: ask the loops to stop
      g_first_ns.store(monotonic_ns());
      if (g_state.compare_exchange_weak(s, s | sig)) {
        g_stop.store(true);
        return;
      }
    } else if ((s & 0xffu) == sig && monotonic_ns() - g_first_ns.load() < kDuplicateNs) {
      return;  // a copy of the first
    } else if (s & kWriting) {  // a second one during a write: exit when the file is complete
      if (g_state.compare_exchange_weak(s, s | (sig << 8))) return;
    } else {
      _exit(128 + signal);  // a second one: at once (async-signal-safe)
    }
  }
}

void install(int signal, struct sigaction* previous) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(signal, &action, previous);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_state.store(0);
  install(SIGINT, &previous_int_);
  install(SIGTERM, &previous_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

const std::atomic<bool>* StopSignals::stop_flag() const { return &g_stop; }

int StopSignals::received() const { return static_cast<int>(g_state.load() & 0xffu); }

int StopSignals::exit_code(int done) const { return received() ? 128 + received() : done; }

StopSignals::Writing::Writing() { g_state.fetch_or(kWriting); }

StopSignals::Writing::~Writing() {
  const unsigned s = g_state.fetch_and(~kWriting);
  const int pending = static_cast<int>((s >> 8) & 0xffu);
  if (pending) {
    std::cout.flush();
    std::fflush(nullptr);
    std::cerr << "candela: a second signal arrived while writing; exiting after completing that file\n";
    _exit(128 + pending);
  }
}

}  // namespace candela
