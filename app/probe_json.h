#pragma once
// A probe's results as `candela measure` writes them in its JSON (value,
// std_error, ci95, bias estimate, grid statistics, samples, warnings): shared
// with `candela merge`, so that merged parts read exactly like one run.

#include <nlohmann/json.hpp>

#include "integrators/probe_runner.h"

namespace candela {

nlohmann::ordered_json probe_result_json(const ProbeResult& result);

}  // namespace candela
