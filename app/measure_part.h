#pragma once
// The measure side of a split run (part_option.h): what a part adds to its
// JSON so that `candela merge` can combine the parts exactly, and the merge.
//
// A part's JSON has, beside what every measurement has:
//   "part": {"index", "count", "sample_begin", "sample_end", "samples_total",
//            "scene_hash", "settings", "settings_hash"}
//   per probe "moments": per point {"photopic": [n, mean, m2],
//            "scotopic": [n, mean, m2], "bias_fit": [n, 7 sums] (sppm),
//            "non_finite", "warnings"} (m2: the sum of squared deviations)
// The merged JSON has the same probe fields, computed from the combined
// moments (Chan et al.), "run" with the summed time and stopped_early if any
// part stopped early, and "merged_from": {"count", "parts", "missing",
// "stopped_early_parts", "files", "scene_hash", "settings", "settings_hash"}.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/part_option.h"
#include "integrators/probe_runner.h"

namespace candela {

// The canonical settings of a measurement: total samples (passes), seed, depth, roulette and the integrator record.
std::string measure_part_settings(const nlohmann::ordered_json& integrator, const ProbeRunSettings& settings,
                                  std::uint64_t total);

void add_measure_part_record(nlohmann::ordered_json& out, const ProbeRun& run, const PartSpec& part,
                             const SampleRange& range, std::uint64_t total, const std::string& scene_hash,
                             const std::string& settings);

// Merges part files; throws std::invalid_argument naming the files for parts that cannot be merged (not parts,
// different scenes or settings, duplicates, an incomplete set without allow_incomplete).
nlohmann::ordered_json merge_measure_parts(const std::vector<std::string>& files, bool allow_incomplete);

}  // namespace candela
