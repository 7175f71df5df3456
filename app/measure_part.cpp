#include "app/measure_part.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "app/probe_json.h"
#include "candela/version.h"

namespace candela {
namespace {

using ojson = nlohmann::ordered_json;

ojson moments(const RunningStatistics& s) { return ojson::array({s.count(), s.mean(), s.m2()}); }

RunningStatistics statistics_of(const ojson& j) {
  return RunningStatistics::from_moments(j.at(0).get<std::uint64_t>(), j.at(1).get<double>(), j.at(2).get<double>());
}

struct PartFile {
  std::string path;
  ojson json;
  std::uint64_t index = 0, count = 0;
};

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The field of a part's "part" record, or a clear error naming the file.
const ojson& part_field(const PartFile& f, const char* key) {
  const ojson& p = f.json.at("part");
  if (!p.contains(key)) throw std::invalid_argument(f.path + ": part: expected the key '" + key + "'");
  return p.at(key);
}

ProbeDescription::Kind kind_of(const std::string& type, const std::string& path) {
  if (type == "illuminance") return ProbeDescription::Kind::illuminance;
  if (type == "luminance") return ProbeDescription::Kind::luminance;
  if (type == "illuminance_grid") return ProbeDescription::Kind::illuminance_grid;
  throw std::invalid_argument(path + ": probes: type: expected illuminance, luminance or illuminance_grid, got '" +
                              type + "'");
}

}  // namespace

std::string measure_part_settings(const ojson& integrator, const ProbeRunSettings& settings, std::uint64_t total) {
  return canonical_settings({{"command", "measure"},
                             {"samples", std::to_string(total)},
                             {"seed", std::to_string(settings.seed)},
                             {"max_depth", std::to_string(settings.tracer.max_depth)},
                             {"roulette_threshold", nlohmann::json(settings.tracer.roulette_threshold).dump()},
                             {"integrator", integrator.dump()}});
}

void add_measure_part_record(ojson& out, const ProbeRun& run, const PartSpec& part, const SampleRange& range,
                             std::uint64_t total, const std::string& scene_hash, const std::string& settings) {
  for (std::size_t i = 0; i < run.probes.size(); ++i) {
    ojson points = ojson::array();
    for (const ProbePointResult& pt : run.probes[i].points) {
      ojson m{{"photopic", moments(pt.photopic)}, {"scotopic", moments(pt.scotopic)}, {"non_finite", pt.non_finite}};
      if (pt.photopic_bias.count()) {
        ojson fit = ojson::array({pt.photopic_bias.count()});
        for (double v : pt.photopic_bias.sums()) fit.push_back(v);
        m["bias_fit"] = fit;
      }
      points.push_back(m);
    }
    out["probes"][i]["moments"] = {{"points", points}, {"warnings", run.probes[i].warnings}};
  }
  out["part"] = {{"index", part.index},
                 {"count", part.count},
                 {"sample_begin", range.begin},
                 {"sample_end", range.end},
                 {"samples_total", total},
                 {"scene_hash", scene_hash},
                 {"settings", settings},
                 {"settings_hash", text_hash(settings)}};
}

ojson merge_measure_parts(const std::vector<std::string>& files, bool allow_incomplete) {
  if (files.empty()) throw std::invalid_argument("expected part files");
  std::vector<PartFile> parts;
  for (const std::string& path : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(path + ": cannot read the file");
    PartFile f{path, ojson::parse(in, nullptr, false)};
    if (f.json.is_discarded() || !f.json.is_object()) throw std::invalid_argument(path + ": expected a JSON object");
    if (!f.json.contains("part") || !f.json.contains("probes"))
      throw std::invalid_argument(path + ": part: expected a part of a split run (written by `candela measure --part "
                                  "k/N --json`); this file has no \"part\" record");
    if (!part_field(f, "index").is_number_unsigned() || !part_field(f, "count").is_number_unsigned())
      throw std::invalid_argument(path + ": part: expected whole numbers for index and count");
    f.index = part_field(f, "index").get<std::uint64_t>();
    f.count = part_field(f, "count").get<std::uint64_t>();
    if (f.count == 0) throw std::invalid_argument(path + ": part.count: expected at least 1");
    parts.push_back(std::move(f));
  }
  const PartFile& first = parts.front();
  for (const char* key : {"count", "scene_hash", "settings_hash", "samples_total"})
    for (const PartFile& f : parts)
      if (part_field(f, key) != part_field(first, key)) {
        const std::string what = std::string(key) == "scene_hash"      ? "different scenes"
                                 : std::string(key) == "settings_hash" ? "different settings"
                                                                       : std::string("a different ") + key;
        throw std::invalid_argument("" + f.path + " and " + first.path + " are parts of " + what + " (part." +
                                    key + " " + part_field(f, key).dump() + " vs " + part_field(first, key).dump() +
                                    "): only parts of one run merge");
      }
  const std::uint64_t n = first.count;
  std::map<std::uint64_t, std::string> seen;
  for (const PartFile& f : parts) {
    if (f.index >= n) throw std::invalid_argument(f.path + ": part.index " + std::to_string(f.index) + " is not below part.count " + std::to_string(n));
    const auto [it, fresh] = seen.emplace(f.index, f.path);
    if (!fresh)
      throw std::invalid_argument("" + f.path + " and " + it->second + " are both part " +
                                  std::to_string(f.index) + "/" + std::to_string(n) + " (duplicate parts)");
  }
  std::vector<std::uint64_t> missing;
  for (std::uint64_t k = 0; k < n; ++k)
    if (!seen.count(k)) missing.push_back(k);
  if (!missing.empty() && !allow_incomplete) {
    std::vector<std::string> m;
    for (auto k : missing) m.push_back(std::to_string(k));
    throw std::invalid_argument("incomplete set: parts " + list(m) + " of " + std::to_string(n) +
                                " are missing from " + list(files) + " (--allow-incomplete merges what is there)");
  }

  // Probe by probe, point by point: the parts' moments combined (Chan et al.), then the same fields as one run.
  const ojson& probes0 = first.json.at("probes");
  std::vector<ProbeDescription> descriptions(probes0.size());
  std::vector<ProbeResult> results(probes0.size());
  for (std::size_t i = 0; i < probes0.size(); ++i) try {
    const ojson& p = probes0[i];
    ProbeDescription& d = descriptions[i];
    d.name = p.at("name").get<std::string>();
    d.kind = kind_of(p.at("type").get<std::string>(), first.path);
    if (d.kind == ProbeDescription::Kind::illuminance_grid)
      d.counts[0] = p.at("counts")[0].get<int>(), d.counts[1] = p.at("counts")[1].get<int>();
    d.scotopic = p.contains("scotopic_value");
    ProbeResult& r = results[i];
    r.probe = &d;
    const std::size_t count = p.at("moments").at("points").size();
    r.points.resize(count);
    if (p.contains("points"))
      for (std::size_t k = 0; k < count; ++k) {
        const ojson& pos = p["points"].at(k).at("position");
        r.points[k].position = {pos[0].get<float>(), pos[1].get<float>(), pos[2].get<float>()};
      }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(first.path + ": probes[" + std::to_string(i) + "]: expected the fields a part of "
                                "`candela measure --part` writes (" + e.what() + ")");
  }
  ojson stopped = ojson::array(), indices = ojson::array(), names = ojson::array();
  double total_time = 0.0;
  std::sort(parts.begin(), parts.end(), [](const PartFile& a, const PartFile& b) { return a.index < b.index; });
  for (const PartFile& f : parts) try {
    const ojson& probes = f.json.at("probes");
    if (probes.size() != probes0.size())
      throw std::invalid_argument("" + f.path + " has " + std::to_string(probes.size()) + " probes, " +
                                  first.path + " " + std::to_string(probes0.size()));
    for (std::size_t i = 0; i < probes.size(); ++i) {
      const ojson& m = probes[i].at("moments");
      ProbeResult& r = results[i];
      if (probes[i].at("name") != probes0[i].at("name") || m.at("points").size() != r.points.size())
        throw std::invalid_argument("" + f.path + ": probe " + std::to_string(i) + " differs from " + first.path);
      for (std::size_t k = 0; k < r.points.size(); ++k) {
        const ojson& q = m["points"][k];
        ProbePointResult& out = r.points[k];
        out.photopic.merge(statistics_of(q.at("photopic")));
        out.scotopic.merge(statistics_of(q.at("scotopic")));
        out.non_finite += q.at("non_finite").get<std::uint64_t>();
        if (q.contains("bias_fit")) {
          const ojson& b = q["bias_fit"];
          std::array<double, 7> sums{};
          for (std::size_t j = 0; j < sums.size(); ++j) sums[j] = b.at(j + 1).get<double>();
          out.photopic_bias.merge(ProgressiveBiasFit::from_sums(b.at(0).get<std::uint64_t>(), sums));
        }
      }
      for (const auto& w : m.at("warnings"))
        if (std::find(r.warnings.begin(), r.warnings.end(), w.get<std::string>()) == r.warnings.end())
          r.warnings.push_back(w.get<std::string>());
      r.time_s += probes[i].value("time_s", 0.0);
    }
    const bool stopped_early = f.json.contains("run") && f.json["run"].value("stopped_early", false);
    if (stopped_early) stopped.push_back(f.index);
    if (f.json.contains("run")) total_time += f.json["run"].value("total_time_s", 0.0);
    indices.push_back(f.index);
    names.push_back(f.path);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(f.path + ": probes: expected the fields a part of `candela measure --part` writes (" +
                                e.what() + ")");
  }

  ojson out;
  out["probes"] = ojson::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    ojson j = probe_result_json(results[i]);
    // Kept, so that the merged file states its moments too.
    ojson points = ojson::array();
    for (const ProbePointResult& pt : results[i].points) {
      ojson q{{"photopic", moments(pt.photopic)}, {"scotopic", moments(pt.scotopic)}, {"non_finite", pt.non_finite}};
      if (pt.photopic_bias.count()) {
        ojson fit = ojson::array({pt.photopic_bias.count()});
        for (double v : pt.photopic_bias.sums()) fit.push_back(v);
        q["bias_fit"] = fit;
      }
      points.push_back(q);
    }
    j["moments"] = {{"points", points}, {"warnings", results[i].warnings}};
    out["probes"].push_back(j);
  }
  out["run"] = first.json.value("run", ojson::object());
  out["run"]["total_time_s"] = total_time;
  out["run"]["stopped_early"] = !stopped.empty();
  out["run"]["candela_version"] = kVersion;
  out["merged_from"] = {{"count", n},
                        {"parts", indices},
                        {"missing", missing},
                        {"stopped_early_parts", stopped},
                        {"files", names},
                        {"samples_total", part_field(first, "samples_total")},
                        {"scene_hash", part_field(first, "scene_hash")},
                        {"settings", part_field(first, "settings")},
                        {"settings_hash", part_field(first, "settings_hash")}};
  return out;
}

}  // namespace candela
