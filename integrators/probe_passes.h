#pragma once
// The pass loop that the pass-based integrators' probes share (photon, sppm):
// each pass gives every probe point one independent estimate; passes go on to
// settings.samples (a minimum with a relative-error target), or until every
// point's error is below settings.rel_error of its value, a time limit or a
// cancel. With a progressive radius (radius2_scale set), every point also fits
// the bias of its mean (ProgressiveBiasFit) and the stopping rule takes the
// total error sqrt(se^2 + bias^2 + se_bias^2). Progress goes to settings.on_round.

#include <cstdint>
#include <functional>
#include <vector>

#include "integrators/probe_points.h"
#include "integrators/probe_runner.h"

namespace candela {

struct ProbePassValue {
  double photopic = 0.0, scotopic = 0.0;
};

// estimate(pass, values): one value per point (values has points.size() entries). run must be laid out by
// enumerate_probe_points for these points.
void run_probe_passes(const std::vector<ProbePoint>& points, const ProbeRunSettings& settings, ProbeRun& run,
                      const std::function<void(std::uint64_t, std::vector<ProbePassValue>&)>& estimate,
                      const std::function<double(std::uint64_t)>& radius2_scale = {});

}  // namespace candela
