// The benchmark's work without Google Benchmark's repetitions, for profilers
// (perf record, valgrind --tool=callgrind): renders the Cornell box of
// bench_support.h, or replays the rays of one such render through Embree.
//
//   candela_profile render [passes] [threads] [sampler] [scene.json]
//                                     passes renders of 1 spp (default 1, 1 thread, owen-sobol, the Cornell box;
//                                     a scene file's camera at 512 pixels wide, max depth 5;
//                                     cornell-mesh-sphere:N adds a sphere of N x N triangles to the box)
//   candela_profile replay [passes] [threads] [sampler] [scene.json]
//                                     record once, then replay passes times
//   candela_profile minimal [passes] [threads=1]   the same passes of bench/minimal_path_tracer.h (one thread)
//   candela_profile minimal-replay [passes] [threads=1]
//                                     its rays, recorded once, replayed passes times
//   candela_profile image FILE SPP SEED           writes each pixel's mean Y and its standard error
//   candela_profile compare FILE_A FILE_B         how far apart two such images are, in standard errors
//   candela_profile checksum FILE.exr             a hash of every channel's pixel bits (not the header, which
//                                                 holds timings), to show that a change keeps an image bit-identical

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_support.h"
#include "bench/minimal_path_tracer.h"
#include "imaging/exr_reader.h"
#include "integrators/film.h"
#include "integrators/sampler_kind.h"

namespace {

using namespace candela;
using namespace candela::bench;

int write_image(const std::string& file, int spp, std::uint64_t seed) {
  const CornellBox& box = cornell_box();
  RenderSettingsResolved s = bench_settings(0);
  s.spp = spp;
  s.seed = seed;
  Film film(kSize, kSize);
  render_image(*box.scene, box.camera, s, film, {});
  std::ofstream out(file, std::ios::binary);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      double xyz[3];
      film.xyz(x, y, xyz);
      const double v[2] = {xyz[1], film.y_standard_error(x, y)};
      out.write(reinterpret_cast<const char*>(v), sizeof(v));
    }
  return out ? 0 : 1;
}

// The minimal path tracer's passes, or the replay of its rays, timed as render and replay are.
int minimal(bool replay_rays, int passes) {
  const CornellBox& box = cornell_box();
  const MinimalPathTracer tracer(box);
  std::vector<RecordedRay> rays;
  if (replay_rays) tracer.render(kMaxDepth, kSeed, &rays);
  const double wall0 = wall_seconds(), cpu0 = process_cpu_seconds();
  MinimalRun total;
  if (replay_rays) {
    std::uint64_t hits = 0;
    for (int i = 0; i < passes; ++i) hits += replay(box.scene->geometry().embree_scene(), rays, 1);
    std::printf("minimal-replay: %zu rays, %llu hits\n", rays.size(), static_cast<unsigned long long>(hits));
  } else {
    for (int i = 0; i < passes; ++i) {
      const MinimalRun r = tracer.render(kMaxDepth, kSeed);
      total.sum += r.sum;
      total.rays += r.rays;
    }
    const double paths = static_cast<double>(box.camera.width()) * box.camera.height() * passes;
    std::printf("minimal: mean path radiance %.6g at 550 nm, %.2f rays/path (%llu camera, %llu bounce, %llu shadow)\n",
                total.sum / paths, static_cast<double>(total.rays.total()) / paths,
                static_cast<unsigned long long>(total.rays.camera), static_cast<unsigned long long>(total.rays.bounce),
                static_cast<unsigned long long>(total.rays.shadow));
  }
  std::printf("%s: %d passes, 1 thread: %.3f s wall, %.3f s CPU\n", replay_rays ? "minimal-replay" : "minimal", passes,
              wall_seconds() - wall0, process_cpu_seconds() - cpu0);
  return 0;
}

int compare_images(const std::string& a_file, const std::string& b_file) {
  const auto read = [](const std::string& f) {
    std::vector<double> v(2 * static_cast<std::size_t>(kSize) * kSize);
    std::ifstream in(f, std::ios::binary);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
    return v;
  };
  const std::vector<double> a = read(a_file), b = read(b_file);
  double chi2 = 0.0, sum_a = 0.0, sum_b = 0.0, var_a = 0.0, var_b = 0.0, max_abs = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); i += 2) {
    sum_a += a[i], sum_b += b[i], var_a += a[i + 1] * a[i + 1], var_b += b[i + 1] * b[i + 1];
    max_abs = std::max(max_abs, std::abs(a[i] - b[i]));
    const double v = a[i + 1] * a[i + 1] + b[i + 1] * b[i + 1];
    if (v > 0.0) chi2 += (a[i] - b[i]) * (a[i] - b[i]) / v, ++n;
  }
  const double pixels = static_cast<double>(a.size() / 2);
  std::printf("mean Y %.6f vs %.6f cd/m2 (difference %.3g standard errors); chi2 per pixel %.4f over %zu pixels; "
              "largest |difference| %.3g cd/m2\n",
              sum_a / pixels, sum_b / pixels, (sum_a - sum_b) / std::sqrt(var_a + var_b),
              chi2 / static_cast<double>(n), n, max_abs);
  return 0;
}

// FNV-1a over the channel names and the bits of their values, channel by channel in name order.
int checksum_exr(const std::string& file) {
  const ExrChannels exr = read_exr_channels(file);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto add = [&h](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ULL;
  };
  for (const auto& [name, values] : exr.channels) {
    add(name.data(), name.size());
    add(values.data(), values.size() * sizeof(float));
  }
  std::printf("%016llx  %s (%dx%d, %zu channels)\n", static_cast<unsigned long long>(h), file.c_str(), exr.width,
              exr.height, exr.channels.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "render";
  if (mode == "image" && argc == 5)
    return write_image(argv[2], std::atoi(argv[3]), std::strtoull(argv[4], nullptr, 10));
  if (mode == "compare" && argc == 4) return compare_images(argv[2], argv[3]);
  if (mode == "checksum" && argc == 3) {
    try {
      return checksum_exr(argv[2]);
    } catch (const std::exception& e) {  // a missing or unreadable file: say so, no abort
      std::fprintf(stderr, "candela_profile: %s\n", e.what());
      return 2;
    }
  }
  const int passes = argc > 2 ? std::atoi(argv[2]) : 1;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  if ((mode == "minimal" || mode == "minimal-replay") && passes >= 1 && threads == 1 && argc <= 4)
    return minimal(mode == "minimal-replay", passes);
  if ((mode != "render" && mode != "replay") || passes < 1 || threads < 1 || argc > 6) {
    std::fprintf(stderr, "usage: candela_profile render|replay [passes >= 1] [threads >= 1] [sampler] [scene.json]\n"
                         "       candela_profile minimal|minimal-replay [passes >= 1] [1]\n"
                         "       candela_profile image FILE SPP SEED | compare FILE_A FILE_B | checksum FILE.exr\n");
    return 2;
  }
  RenderSettingsResolved settings = bench_settings(threads);
  std::unique_ptr<CornellBox> loaded;
  try {
    if (argc > 4) settings.tracer.sampler = parse_sampler_kind(argv[4], "candela_profile");
    if (argc > 5) {
      const std::string scene = argv[5];
      const std::string mesh_sphere = "cornell-mesh-sphere:";
      loaded = std::make_unique<CornellBox>(
          scene.rfind(mesh_sphere, 0) == 0 ? cornell_box_with_mesh_sphere(std::stoi(scene.substr(mesh_sphere.size())))
                                           : load_bench_scene(scene));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "candela_profile: %s\n", e.what());
    return 2;
  }
  const CornellBox& box = loaded ? *loaded : cornell_box();
  const double wall0 = wall_seconds(), cpu0 = process_cpu_seconds();
  RayCounts rays;
  if (mode == "render") {
    Film film(box.camera.width(), box.camera.height());
    for (int i = 0; i < passes; ++i) rays += render_image(*box.scene, box.camera, settings, film, {}).rays;
  } else {
    RenderSettingsResolved record = settings;
    record.threads = 0;
    const Recording rec = record_rays(box, record);
    const double w = wall_seconds(), c = process_cpu_seconds();
    std::uint64_t hits = 0;
    for (int i = 0; i < passes; ++i) hits += replay(box.scene->geometry().embree_scene(), rec.rays, threads);
    const auto n = static_cast<std::uint64_t>(passes);
    rays = {rec.counts.camera * n, rec.counts.bounce * n, rec.counts.shadow * n};
    std::printf("replay: %llu hits, %.3f s wall, %.3f s CPU\n", static_cast<unsigned long long>(hits),
                wall_seconds() - w, process_cpu_seconds() - c);
  }
  const double wall = wall_seconds() - wall0, cpu = process_cpu_seconds() - cpu0;
  const double samples = static_cast<double>(box.camera.width()) * box.camera.height() * kSpp * passes;
  std::printf("%s: %d x %dx%d at 1 spp, depth %d, %d threads: %.3f s wall, %.3f s CPU, %.0f samples/CPU-s, "
              "%.2f rays/sample (%llu camera, %llu bounce, %llu shadow)\n",
              mode.c_str(), passes, box.camera.width(), box.camera.height(), settings.tracer.max_depth, threads, wall,
              cpu, samples / cpu,
              static_cast<double>(rays.total()) / samples, static_cast<unsigned long long>(rays.camera),
              static_cast<unsigned long long>(rays.bounce), static_cast<unsigned long long>(rays.shadow));
  return 0;
}
