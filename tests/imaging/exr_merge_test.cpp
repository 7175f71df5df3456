#include "imaging/exr_merge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "imaging/exr_reader.h"
#include "imaging/exr_writer.h"
#include "scratch_directory.h"

namespace candela {
namespace {

using test::ScratchDirectory;

// Pixel i of part k has these Y samples (a known stream per pixel, split unevenly between two parts).
std::vector<double> samples_of(int part, int pixel) {
  std::vector<double> v;
  const int n = part == 0 ? 1 + pixel : 3;  // part 0: 1, 2, 3, 4 samples; part 1: 3 each
  for (int j = 0; j < n; ++j) v.push_back(10.0 * (pixel + 1) + (part == 0 ? 1.5 : -2.25) * j + 0.125 * part);
  return v;
}

void write_part(const std::filesystem::path& path, int part, const std::string& settings_hash = "abc") {
  XyzImage image(2, 2, SpectralBinning::parse("500:600:100"));
  image.add_y_standard_error();
  ExrExtraChannel n{kSamplesChannel, {}, {}}, m2{kYSecondMomentChannel, {}, {}};
  for (int i = 0; i < 4; ++i) {
    const auto s = samples_of(part, i);
    double mean = 0.0;
    for (double x : s) mean += x / static_cast<double>(s.size());
    double d2 = 0.0;
    for (double x : s) d2 += (x - mean) * (x - mean);
    image.set_xyz(i % 2, i / 2, {2.0 * mean, mean, 0.5 * mean});
    image.spectrum(i % 2, i / 2)[0] = static_cast<float>(mean / 100.0);
    n.uint_values.push_back(static_cast<std::uint32_t>(s.size()));
    m2.float_values.push_back(static_cast<float>(d2));
  }
  RenderMetadata meta;
  meta.extra = {{"candela.part", std::to_string(part) + "/2"}, {"candela.sceneHash", "0123"},
                {"candela.settingsHash", settings_hash}, {"candela.part.samplesTotal", "4"},
                {"candela.stoppedEarly", "false"}};
  write_exr(path, image, meta, {n, m2});
}

// The merge is Chan et al.'s: the same mean, count and standard error as all the samples of both parts taken at once.
TEST(imaging_ExrMerge, CombinesCountsMeansAndSecondMomentsExactly) {
  ScratchDirectory dir;
  write_part(dir.path() / "p0.exr", 0);
  write_part(dir.path() / "p1.exr", 1);
  const auto r = merge_exr_parts({dir.path() / "p1.exr", dir.path() / "p0.exr"}, dir.path() / "m.exr", false);
  EXPECT_EQ(r.parts, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_TRUE(r.missing.empty());
  EXPECT_EQ(r.min_samples, 4u);
  const ExrChannels m = read_exr_channels(dir.path() / "m.exr");
  for (int i = 0; i < 4; ++i) {
    std::vector<double> all = samples_of(0, i);
    for (double x : samples_of(1, i)) all.push_back(x);
    const double n = static_cast<double>(all.size());
    double mean = 0.0, var = 0.0;
    for (double x : all) mean += x / n;
    for (double x : all) var += (x - mean) * (x - mean) / (n - 1.0);
    EXPECT_EQ(m.channels.at("samples")[i], static_cast<float>(n));
    EXPECT_NEAR(m.channels.at("Y")[i], mean, 1e-6 * mean);
    EXPECT_NEAR(m.channels.at("X")[i], 2.0 * mean, 2e-6 * mean);
    EXPECT_NEAR(m.channels.at("S0.550,000000nm")[i], mean / 100.0, 1e-8 * mean);
    EXPECT_NEAR(m.channels.at("stderr.Y")[i], std::sqrt(var / n), 1e-5 * std::sqrt(var / n));
    EXPECT_NEAR(m.channels.at("m2.Y")[i], var * (n - 1.0), 1e-5 * var * n);
  }
  EXPECT_EQ(m.attributes.at("candela.merge.parts"), "0,1");
  EXPECT_EQ(m.attributes.at("candela.merge.partCount"), "2");
  EXPECT_EQ(m.attributes.count("candela.part"), 0u);
  EXPECT_EQ(m.attributes.at("candela.samplesPerPixel"), "4");
}

TEST(imaging_ExrMerge, RefusesOtherSettingsDuplicatesGapsAndNonParts) {
  ScratchDirectory dir;
  write_part(dir.path() / "p0.exr", 0);
  write_part(dir.path() / "q1.exr", 1, "other");
  const auto out = dir.path() / "m.exr";
  const auto message = [&](const std::vector<std::filesystem::path>& files, bool allow) {
    try {
      merge_exr_parts(files, out, allow);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({dir.path() / "p0.exr", dir.path() / "q1.exr"}, false).find("different settings"), std::string::npos);
  EXPECT_NE(message({dir.path() / "p0.exr", dir.path() / "p0.exr"}, false).find("duplicate"), std::string::npos);
  EXPECT_NE(message({dir.path() / "p0.exr"}, false).find("parts 1 of 2 are missing"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
  XyzImage plain(2, 2);
  write_exr(dir.path() / "plain.exr", plain);
  EXPECT_NE(message({dir.path() / "plain.exr"}, false).find("plain.exr: candela.part"), std::string::npos);
  const auto r = merge_exr_parts({dir.path() / "p0.exr"}, out, true);
  EXPECT_EQ(r.missing, (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(read_exr_channels(out).attributes.at("candela.merge.missingParts"), "1");
}

}  // namespace
}  // namespace candela
