#include "integrators/probe_passes.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace candela {

void run_probe_passes(const std::vector<ProbePoint>& points, const ProbeRunSettings& settings, ProbeRun& run,
                      const std::function<void(std::uint64_t, std::vector<ProbePassValue>&)>& estimate,
                      const std::function<double(std::uint64_t)>& radius2_scale) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const std::uint64_t min_passes = std::min(settings.samples, settings.max_samples);
  const std::uint64_t max_passes = settings.rel_error ? settings.max_samples : min_passes;
  run.converged = !settings.rel_error;
  std::vector<ProbePassValue> values(points.size());
  for (std::uint64_t pass = 0; pass < max_passes; ++pass) {
    if (pass > 0 && ((settings.cancel && settings.cancel->load()) ||
                     (settings.time_limit_s > 0.0 && elapsed() > settings.time_limit_s))) {
      run.stopped_early = true;
      break;
    }
    estimate(settings.first_sample + pass, values);
    const double t = radius2_scale ? radius2_scale(settings.first_sample + pass) : 0.0;
    bool all_converged = true;
    for (std::size_t k = 0; k < points.size(); ++k) {
      ProbePointResult& out = run.probes[points[k].probe].points[points[k].index];
      const bool finite = std::isfinite(values[k].photopic) && std::isfinite(values[k].scotopic);
      out.non_finite += !finite;
      const double photopic = finite ? values[k].photopic : 0.0, scotopic = finite ? values[k].scotopic : 0.0;
      out.photopic.add(photopic);
      out.scotopic.add(scotopic);
      if (radius2_scale) out.photopic_bias.add(photopic, t);
      if (!settings.rel_error) continue;
      const double se = out.photopic.standard_error();
      double total = se;
      if (radius2_scale) {
        const double b = out.photopic_bias.bias(), sb = out.photopic_bias.bias_standard_error();
        total = std::sqrt(se * se + b * b + sb * sb);
      }
      all_converged = all_converged && out.photopic.count() >= 3 && total <= *settings.rel_error * std::abs(out.photopic.mean());
    }
    const std::uint64_t done = pass + 1;
    const double seconds = elapsed();
    for (auto& r : run.probes) r.time_s = seconds / static_cast<double>(std::max<std::size_t>(1, run.probes.size()));
    if (settings.on_round) {
      ProbeProgress progress;
      progress.elapsed_s = seconds;
      progress.samples_done = done * points.size();
      // Without a relative-error target the passes left are known; with one, at least those up to the minimum.
      const std::uint64_t left = done < min_passes ? min_passes - done : (settings.rel_error ? 0 : max_passes - done);
      progress.samples_remaining = left * points.size();
      progress.eta_s = seconds * static_cast<double>(left) / static_cast<double>(done);
      settings.on_round(progress, run);
    }
    if (settings.rel_error && all_converged && done >= min_passes) {
      run.converged = true;
      break;
    }
  }
  run.total_time_s = elapsed();
}

}  // namespace candela
