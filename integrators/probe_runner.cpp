#include "integrators/probe_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

namespace candela {
namespace {

struct Point {
  std::size_t probe = 0, index = 0;
  glm::vec3 position{0.0f}, normal{0.0f}, direction{0.0f};
  float aperture = 0.0f;
  bool luminance = false;
};

// The total sample count at which st's standard error would meet rel_error,
// as far as its samples so far tell (the error falls as 1 / sqrt(n));
// nullopt when they cannot tell (fewer than two samples, a zero mean or a
// zero error).
std::optional<double> samples_needed(const RunningStatistics& st, double rel_error) {
  if (st.count() < 2) return std::nullopt;
  const double goal = rel_error * std::abs(st.mean()), se = st.standard_error();
  if (!(goal > 0.0) || !(se > 0.0) || !std::isfinite(se / goal)) return std::nullopt;
  const double ratio = se / goal;
  return static_cast<double>(st.count()) * ratio * ratio;
}

// The next round's batch: what the prediction says is still missing, 5 % more
// (the variance estimate is itself noisy), between 1/16 of the samples done
// (at least 64) and cap; cap when there is no prediction. Checking the stop
// rule near where it will be met, instead of only after each doubling, saves
// up to half of the samples of a relative-error run. Depends only on the
// merged statistics, so runs stay deterministic whatever the thread count.
std::uint64_t next_batch(std::uint64_t done, std::uint64_t cap, std::optional<double> predicted_total) {
  if (!predicted_total) return cap;
  const std::uint64_t least = std::min(cap, std::max<std::uint64_t>(64, done / 16));
  const double missing = std::ceil(1.05 * *predicted_total) - static_cast<double>(done);
  if (!(missing < static_cast<double>(cap))) return cap;
  return std::max(least, static_cast<std::uint64_t>(std::max(0.0, missing)));
}

}  // namespace

ProbeRun run_probes(const Scene& scene, const std::vector<ProbeDescription>& probes, const ProbeRunSettings& settings) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  std::unique_ptr<tbb::global_control> limit;
  if (settings.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(settings.threads));
  ProbeRun run;
  std::vector<Point> points;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const ProbeDescription& p = probes[i];
    ProbeResult r;
    r.probe = &p;
    if (p.kind == ProbeDescription::Kind::illuminance_grid) {
      for (int b = 0; b < p.counts[1]; ++b)
        for (int a = 0; a < p.counts[0]; ++a) {
          Point q;
          q.probe = i, q.index = r.points.size();
          q.position = p.corner + p.edge1 * ((static_cast<float>(a) + 0.5f) / static_cast<float>(p.counts[0])) +
                       p.edge2 * ((static_cast<float>(b) + 0.5f) / static_cast<float>(p.counts[1]));
          q.normal = p.normal;
          points.push_back(q);
          r.points.push_back({q.position, {}, {}});
        }
    } else {
      Point q;
      q.probe = i, q.position = p.position, q.normal = p.normal, q.direction = p.direction;
      q.luminance = p.kind == ProbeDescription::Kind::luminance;
      q.aperture = p.aperture_deg * std::numbers::pi_v<float> / 180.0f;
      points.push_back(q);
      r.points.push_back({q.position, {}, {}});
    }
    run.probes.push_back(std::move(r));
  }
  const ProbeEstimator estimator(scene, settings.tracer);
  std::vector<double> probe_time(probes.size(), 0.0);
  const auto stop_now = [&] {
    return (settings.cancel && settings.cancel->load()) ||
           (settings.time_limit_s > 0.0 && elapsed() > settings.time_limit_s);
  };
  // Rounds of a batch of samples for every point not yet done.
  std::uint64_t done = 0;
  std::uint64_t batch = std::clamp<std::uint64_t>(settings.samples, 64, 1024);
  std::uint64_t cap = batch;  // doubles every round: the largest next batch
  std::vector<bool> active(points.size(), true);
  while (true) {
    // Without a relative-error target, stop exactly at the requested count.
    const std::uint64_t goal = settings.rel_error ? settings.max_samples : std::min(settings.samples, settings.max_samples);
    const std::uint64_t target = std::min(goal, done + batch);
    std::vector<std::size_t> work;
    for (std::size_t k = 0; k < points.size(); ++k)
      if (active[k]) work.push_back(k);
    if (work.empty()) break;
    // Work items of at most kChunk samples, so that even one probe point keeps
    // every thread busy; each chunk has its own statistics, merged in order
    // afterwards, so the result does not depend on the thread count.
    constexpr std::uint64_t kChunk = 256;
    struct Chunk {
      std::size_t point;
      std::uint64_t first, last;
      RunningStatistics photopic, scotopic;
      double seconds = 0.0;
    };
    std::vector<Chunk> chunks;
    for (std::size_t k : work)
      for (std::uint64_t f = done; f < target; f += kChunk) chunks.push_back({k, f, std::min(target, f + kChunk), {}, {}, 0.0});
    tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) {
      Chunk& ch = chunks[c];
      const Point& q = points[ch.point];
      const auto t0 = clock::now();
      const std::uint64_t key = (static_cast<std::uint64_t>(q.probe) << 32) | q.index;
      for (std::uint64_t s = ch.first; s < ch.last; ++s) {
        SampleStream stream(settings.seed, key, s);
        const ProbeValue v = q.luminance ? estimator.luminance(q.position, q.direction, q.aperture, stream)
                                         : estimator.illuminance(q.position, q.normal, stream);
        ch.photopic.add(std::isfinite(v.photopic) ? v.photopic : 0.0);
        ch.scotopic.add(std::isfinite(v.scotopic) ? v.scotopic : 0.0);
      }
      ch.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    });
    std::vector<double> point_time(points.size(), 0.0);
    for (const Chunk& ch : chunks) {
      const Point& q = points[ch.point];
      ProbePointResult& out = run.probes[q.probe].points[q.index];
      out.photopic.merge(ch.photopic);
      out.scotopic.merge(ch.scotopic);
      point_time[ch.point] += ch.seconds;
    }
    for (std::size_t k = 0; k < points.size(); ++k) probe_time[points[k].probe] += point_time[k];
    done = target;
    if (stop_now()) {
      run.stopped_early = true;
      break;
    }
    bool all_done = true;
    // The samples the slowest active point still needs, when every one can tell.
    bool predictable = settings.rel_error.has_value();
    double predicted = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const auto& st = run.probes[points[k].probe].points[points[k].index].photopic;
      bool ok = done >= settings.samples;
      if (settings.rel_error) ok = ok && st.standard_error() <= *settings.rel_error * std::abs(st.mean());
      active[k] = !ok && done < settings.max_samples;
      all_done = all_done && !active[k];
      if (active[k] && predictable) {
        const std::optional<double> need = samples_needed(st, *settings.rel_error);
        predictable = need.has_value();
        if (need) predicted = std::max({predicted, *need, static_cast<double>(settings.samples)});
      }
    }
    if (all_done) break;
    cap = std::min<std::uint64_t>(cap * 2, 1 << 20);
    batch = next_batch(done, cap, predictable ? std::optional<double>(predicted) : std::nullopt);
  }
  for (std::size_t i = 0; i < probes.size(); ++i) run.probes[i].time_s = probe_time[i];
  if (settings.rel_error) {
    for (const auto& r : run.probes)
      for (const auto& pt : r.points)
        run.converged = run.converged && pt.photopic.standard_error() <= *settings.rel_error * std::abs(pt.photopic.mean());
  }
  run.total_time_s = elapsed();
  return run;
}

}  // namespace candela
