#pragma once
// Stopping a render or a measurement on SIGINT (Ctrl-C) or SIGTERM (what a
// batch scheduler sends at a job's time limit).
//
// The first signal sets a flag that the render and probe loops poll at their
// safe points (between tiles and passes); the command then writes what was
// computed, flagged stoppedEarly, and exits with 128 + the signal's number
// (130 for SIGINT, 143 for SIGTERM). The same signal again within 0.2 s is
// taken for a copy of the first (`timeout` and process-group kills deliver
// one request twice) and ignored. A second signal exits at once with
// _exit(128 + its number), writing nothing more; if it arrives while an
// output file is being written (inside a StopSignals::Writing scope), the
// exit waits until that file is complete under its final name, so that
// neither a partial file nor a temporary is left behind.
//
// Signal handlers can reach only process-wide state, so the state lives in
// stop_signals.cpp as three lock-free atomics and nothing else: the stop flag
// the loops poll (their interface takes an std::atomic<bool>), one word
// holding the first signal's number and whether a file is being written, and
// the first signal's time.
// Hence at most one StopSignals may exist at a time.

#include <atomic>
#include <csignal>

namespace candela {

class StopSignals {
 public:
  // Installs the handler (sigaction) for SIGINT and SIGTERM and clears the state.
  StopSignals();
  // Restores the handlers that were installed before.
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Set by the first signal: for RenderControl::cancel and ProbeRunSettings::cancel.
  const std::atomic<bool>* stop_flag() const;
  // The first signal received (SIGINT or SIGTERM), or 0.
  int received() const;
  // 128 + the first signal's number if one arrived, else done.
  int exit_code(int done) const;

  // While one is alive, a second signal waits for it to end (the file being
  // written is complete and renamed), then the process exits.
  class Writing {
   public:
    Writing();
    ~Writing();
    Writing(const Writing&) = delete;
    Writing& operator=(const Writing&) = delete;
  };

 private:
  struct sigaction previous_int_ {}, previous_term_{};
};

}  // namespace candela
