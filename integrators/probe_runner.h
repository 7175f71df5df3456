#pragma once
// Estimates every probe of a scene to a stopping rule (a number of samples,
// a relative standard error, a time budget), in parallel, deterministically
// for a given seed: sample i of probe point k always uses the same random
// numbers, whatever the thread count.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "integrators/probe_estimator.h"
#include "integrators/progressive_bias.h"
#include "integrators/running_statistics.h"
#include "scenes/probe_description.h"
#include "scenes/scene.h"

namespace candela {

struct ProbeRun;

// Where a run stands after a round of samples.
struct ProbeProgress {
  double elapsed_s = 0.0;
  std::uint64_t samples_done = 0;       // over every probe point
  std::uint64_t samples_remaining = 0;  // predicted by the stopping rule (from the variance so far)
  double eta_s = 0.0;                   // elapsed_s * remaining / done
};

struct ProbeRunSettings {
  std::uint64_t samples = 16384;        // per probe point (a minimum when rel_error is set)
  std::optional<double> rel_error;      // continue until std_error <= rel_error * value for every point
  double time_limit_s = 0.0;            // 0: none
  std::uint64_t max_samples = 1ull << 40;
  std::uint64_t seed = 0;
  // The first sample index (pass-based integrators: pass) of the run: samples [first_sample, first_sample +
  // samples) are taken. 0 for a whole run; a part's first index for a share of a split run (sample_range.h).
  std::uint64_t first_sample = 0;
  int threads = 0;
  // Probes stop paths by Russian roulette only once their throughput is
  // below 0.1 (images: 1). Measured with `candela measure --threads 1` in one
  // run: integrating sphere rho 0.9 to a 0.2 % standard error, 1.01 s at
  // threshold 1, 0.18 s at 0.3, 0.056 s at 0.1; the office's 108-point grid
  // to 1 %, 1.81 s, 1.36 s and 1.65 s.
  PathTracerSettings tracer{.roulette_threshold = 0.1f};
  const std::atomic<bool>* cancel = nullptr;
  // Called on the calling thread after every round, with the estimates so far
  // (for progress lines and error-against-time logs).
  std::function<void(const ProbeProgress&, const ProbeRun&)> on_round;
};

struct ProbePointResult {
  glm::vec3 position{0.0f};
  RunningStatistics photopic, scotopic;
  // Progressive estimators (sppm) only: the bias of photopic's mean, estimated from its passes.
  ProgressiveBiasFit photopic_bias;
  // Samples (or passes) whose value was not finite: counted and added as 0, never silently.
  std::uint64_t non_finite = 0;
};

struct ProbeResult {
  const ProbeDescription* probe = nullptr;
  std::vector<ProbePointResult> points;  // one, or the grid's cells (row-major along edge1 then edge2)
  double time_s = 0.0;
  // What the figure cannot be trusted for (light the estimator cannot
  // sample, ...); empty when there is nothing to say.
  std::vector<std::string> warnings;
};

struct ProbeRun {
  std::vector<ProbeResult> probes;
  double total_time_s = 0.0;
  bool stopped_early = false;  // time limit or cancel reached before the target
  bool converged = true;       // rel_error met (true when not requested)
};

ProbeRun run_probes(const Scene& scene, const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings);

}  // namespace candela
