// part_compare SINGLE MERGED: checks that a merged split run equals the single
// run to float rounding (the Slurm job-array test, scripts/cluster-test).
//   EXR: channels Y, every S0.* and stderr.Y (Y, S0.*: within 2e-6 of the
//        value; stderr.Y: within 1e-5 of itself plus 1e-6 of Y), and the
//        merged samples channel equal to candela.part.samplesTotal.
//   JSON: every probe's value (1e-12 relative), std_error (1e-9 relative) and
//        samples (exact).
// Prints the largest deviations; exit 0 when equal, 1 when not, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "imaging/exr_reader.h"

namespace {

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

int compare_exr(const std::string& a_path, const std::string& b_path) {
  const auto a = candela::read_exr_channels(a_path), b = candela::read_exr_channels(b_path);
  if (a.width != b.width || a.height != b.height) {
    std::cerr << "part_compare: image sizes differ\n";
    return 1;
  }
  const auto& y = a.channels.at("Y");
  bool ok = true;
  int compared = 0;
  for (const auto& [name, va] : a.channels) {
    const bool spectral = name.rfind("S0.", 0) == 0;
    if (name != "Y" && name != "stderr.Y" && !spectral) continue;
    if (!b.channels.count(name)) {
      std::cerr << "part_compare: " << b_path << " has no channel " << name << "\n";
      return 1;
    }
    const auto& vb = b.channels.at(name);
    double worst = 0.0, worst_abs = 0.0;
    for (std::size_t i = 0; i < va.size(); ++i) {
      const double tol = name == "stderr.Y" ? 1e-5 * std::abs(va[i]) + 1e-6 * std::abs(y[i]) + 1e-30
                                            : 2e-6 * std::abs(va[i]) + 1e-30;
      const double d = std::abs(static_cast<double>(va[i]) - vb[i]);
      worst = std::max(worst, d / tol), worst_abs = std::max(worst_abs, d);
    }
    ++compared;
    std::printf("%-20s max |single - merged| %.3g (%.3g of the tolerance)\n", name.c_str(), worst_abs, worst);
    ok = ok && worst <= 1.0;
  }
  const std::string total = b.attributes.count("candela.part.samplesTotal") ? b.attributes.at("candela.part.samplesTotal") : "";
  for (float n : b.channels.at("samples"))
    if (std::to_string(static_cast<long long>(n)) != total) {
      std::cerr << "part_compare: merged samples " << n << " per pixel, expected " << total << "\n";
      return 1;
    }
  if (compared < 3) {
    std::cerr << "part_compare: expected Y, stderr.Y and spectral channels\n";
    return 1;
  }
  return ok ? 0 : 1;
}

int compare_json(const std::string& a_path, const std::string& b_path) {
  std::ifstream fa(a_path), fb(b_path);
  const auto a = nlohmann::json::parse(fa), b = nlohmann::json::parse(fb);
  bool ok = a["probes"].size() == b["probes"].size() && !a["probes"].empty();
  for (std::size_t i = 0; ok && i < a["probes"].size(); ++i) {
    const auto &p = a["probes"][i], &q = b["probes"][i];
    const double v = p["value"], w = q["value"], s = p["std_error"], t = q["std_error"];
    const bool same = p["samples"] == q["samples"] && std::abs(v - w) <= 1e-12 * std::abs(v) &&
                      std::abs(s - t) <= 1e-9 * std::abs(s);
    std::printf("%-16s value %.12g vs %.12g, std_error %.6g vs %.6g, samples %s vs %s%s\n",
                p["name"].get<std::string>().c_str(), v, w, s, t, p["samples"].dump().c_str(),
                q["samples"].dump().c_str(), same ? "" : "  DIFFERENT");
    ok = ok && same;
  }
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: part_compare SINGLE MERGED (both .exr or both .json)\n";
    return 2;
  }
  try {
    const std::string a = argv[1], b = argv[2];
    if (ends_with(a, ".exr")) return compare_exr(a, b);
    if (ends_with(a, ".json")) return compare_json(a, b);
    std::cerr << "part_compare: expected .exr or .json files\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "part_compare: " << e.what() << "\n";
    return 2;
  }
}
