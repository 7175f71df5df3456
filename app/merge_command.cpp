#include "app/merge_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/measure_part.h"
#include "imaging/atomic_file.h"
#include "imaging/exr_merge.h"

namespace candela {
namespace {

struct MergeOptions {
  std::vector<std::string> parts;
  std::string output, json;
  bool allow_incomplete = false;
};

std::string join(const std::vector<std::uint64_t>& v) {
  std::string s;
  for (auto k : v) s += (s.empty() ? "" : ", ") + std::to_string(k);
  return s;
}

int run(const MergeOptions& opt) {
  if (opt.output.empty() == opt.json.empty())
    throw std::invalid_argument("expected exactly one of -o OUT.exr (render parts) or --json OUT.json "
                                "(measure parts)");
  if (!opt.output.empty()) {
    std::vector<std::filesystem::path> files(opt.parts.begin(), opt.parts.end());
    const ExrMergeResult r = merge_exr_parts(files, opt.output, opt.allow_incomplete);
    if (!r.missing.empty())
      std::cerr << "candela merge: warning: parts " << join(r.missing) << " of " << r.part_count
                << " are missing (recorded in " << kMergeMissingKey << ")\n";
    if (!r.stopped_early.empty())
      std::cerr << "candela merge: parts " << join(r.stopped_early)
                << " stopped early; merged with the samples they have (" << kMergeStoppedKey << ")\n";
    std::cerr << "candela merge: wrote " << opt.output << " (" << r.width << "x" << r.height << ", " << r.parts.size()
              << " of " << r.part_count << " parts, " << r.min_samples << " spp at least, " << r.total_samples
              << " samples)\n";
    return 0;
  }
  const auto merged = merge_measure_parts(opt.parts, opt.allow_incomplete);
  const auto& m = merged["merged_from"];
  if (!m["missing"].empty())
    std::cerr << "candela merge: warning: parts " << m["missing"].dump() << " of " << m["count"]
              << " are missing (recorded in merged_from.missing)\n";
  if (!m["stopped_early_parts"].empty())
    std::cerr << "candela merge: parts " << m["stopped_early_parts"].dump()
              << " stopped early; merged with the samples they have\n";
  const std::string text = merged.dump(2) + "\n";
  write_file_atomically(opt.json, "JSON results", [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + opt.json);
  });
  for (const auto& p : merged["probes"])
    std::cout << p["name"].get<std::string>() << ": " << p["value"].dump() << " +- " << p["std_error"].dump() << " "
              << p["unit"].get<std::string>() << " (" << p["samples"] << " samples)\n";
  std::cerr << "candela merge: wrote " << opt.json << " (" << m["parts"].size() << " of " << m["count"] << " parts)\n";
  return 0;
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Merge the parts of a split run (render/measure --part k/N) into the result of the whole run");
  cmd->add_option("parts", opt->parts, "Part files: EXR images of render --part, or JSON of measure --part")
      ->required();
  cmd->add_option("-o,--output", opt->output, "Merged EXR image (for render parts)");
  cmd->add_option("--json", opt->json, "Merged JSON results (for measure parts)");
  cmd->add_flag("--allow-incomplete", opt->allow_incomplete,
                "Merge even when parts are missing, recording which (candela.merge.missingParts / merged_from.missing)");
  cmd->callback([opt, &exit_code] {
    try {
      exit_code = run(*opt);
    } catch (const std::invalid_argument& e) {
      std::cerr << "candela merge: " << e.what() << "\n";
      exit_code = 2;
    } catch (const nlohmann::json::exception& e) {
      std::cerr << "candela merge: a part file does not have the expected fields: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::exception& e) {
      std::cerr << "candela merge: " << e.what() << "\n";
      exit_code = 2;
    }
  });
}

}  // namespace candela
