// Equal-error efficiency of the path tracer's samplers (issue 15): the relative
// MSE of an image against a deep reference, per sample and times the CPU
// seconds spent, on the Cornell box and scenes/materials.json at max depth 5.
//
//   build/bench/candela_equal_error_bench [--size 128] [--spp 4,16,64,256] [--threads 2]
//                                         [--reference-spp 16384] [--data bench/data] [--seeds 1]
//                                         [--budgets 4,16,64] (--spp none: budget rows only)
//                                         [--repeat 1] (renders per row; the least CPU time is kept)
//
// The reference of each scene is read from DATA/<scene>-depth5-<W>x<H>.exr; when
// that file is missing it is rendered here (the independent-lattice sampler,
// seed 1000003, --reference-spp samples per pixel), written there, and used.
// Its Y and stderr.Y channels feed app/reference_image_error.h, which subtracts
// the reference's own noise per pixel. The same EXR can be made with the CLI from a
// copy of the scene with "max_depth": 5:
//   candela render SCENE --resolution WxH --spp 16384 --seed 1000003 --sampler independent-lattice -o FILE
//
// Each row renders the image once per seed (seeds 1..--seeds) and reports the
// mean relMSE and the mean process CPU seconds of the render (all threads).
// --budgets adds rows at fixed CPU budgets (seconds, all threads): each
// sampler gets the spp that spends the budget, and the rows compare
// relMSE x CPU seconds at equal cost.
// relMSE is `candela converge`'s: sum_p [(Y_p - Yref_p)^2 - s_p^2] / sum_p Yref_p^2,
// dominated by the brightest pixels (on the Cornell box, the lamp and its
// edges). pixel_relMSE weighs every pixel alike:
// mean_p [(Y_p - Yref_p)^2 - s_p^2] / (Yref_p^2 + (0.01 mean Yref)^2).

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/reference_image_error.h"
#include "bench_support.h"
#include "imaging/exr_writer.h"
#include "integrators/film.h"
#include "integrators/renderer.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

struct Options {
  int size = 128;
  std::vector<int> spp = {4, 16, 64, 256};
  int threads = 2;
  int reference_spp = 16384;
  int seeds = 1;
  int repeat = 1;  // renders per row and seed; the least CPU time is reported (a shared machine's noise only adds)
  std::vector<double> budgets;  // CPU seconds; empty: the --spp rows only
  std::filesystem::path data = std::filesystem::path(CANDELA_SOURCE_DIR) / "bench" / "data";
};

template <typename T>
std::vector<T> parse_list(const std::string& text) {
  std::vector<T> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const double v = std::stod(item);
    if (!(v > 0.0)) throw std::invalid_argument("expected positive values in " + text);
    out.push_back(static_cast<T>(v));
  }
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + ": expected a value");
      return argv[++i];
    };
    if (a == "--size") o.size = std::stoi(value());
    else if (a == "--spp") o.spp = value() == "none" ? std::vector<int>{} : parse_list<int>(argv[i]);
    else if (a == "--threads") o.threads = std::stoi(value());
    else if (a == "--reference-spp") o.reference_spp = std::stoi(value());
    else if (a == "--seeds") o.seeds = std::stoi(value());
    else if (a == "--data") o.data = value();
    else if (a == "--budgets") o.budgets = parse_list<double>(value());
    else if (a == "--repeat") o.repeat = std::max(1, std::stoi(value()));
    else throw std::invalid_argument("unknown option " + a);
  }
  return o;
}

struct Setup {
  std::string name;
  SceneDescription description;
  std::unique_ptr<Scene> scene;
  Camera camera;
};

Setup setup(const std::string& name, int size) {
  SceneDescription d = load_scene_file(std::string(CANDELA_SOURCE_DIR) + "/scenes/" + name + ".json");
  d.render.max_depth = 5;
  auto& c = *d.camera;
  const double aspect = static_cast<double>(c.height) / c.width;
  c.width = size;
  c.height = std::max(1, static_cast<int>(size * aspect + 0.5));
  auto scene = Scene::build(d);
  const Camera camera(c.position, c.look_at, c.up, c.fov_deg, c.width, c.height);
  return {name, std::move(d), std::move(scene), camera};
}

struct Rendered {
  Film film;
  double cpu_s;
};

Rendered render_once(const Setup& s, SamplerKind sampler, int spp, std::uint64_t seed, int threads) {
  const auto& c = *s.description.camera;
  Film film(c.width, c.height);
  RenderSettingsResolved settings;
  settings.spp = spp;
  settings.tracer.max_depth = s.description.render.max_depth;
  settings.tracer.sampler = sampler;
  settings.seed = seed;
  settings.threads = threads;
  const double t0 = bench::process_cpu_seconds();
  render_image(*s.scene, s.camera, settings, film, {});
  return {std::move(film), bench::process_cpu_seconds() - t0};
}

// The same render `repeat` times (bit-identical images: the sampler is deterministic), keeping the least CPU time.
int g_repeat = 1;
Rendered render(const Setup& s, SamplerKind sampler, int spp, std::uint64_t seed, int threads) {
  Rendered best = render_once(s, sampler, spp, seed, threads);
  for (int r = 1; r < g_repeat; ++r) {
    Rendered again = render_once(s, sampler, spp, seed, threads);
    best.cpu_s = std::min(best.cpu_s, again.cpu_s);
  }
  return best;
}

// The per-pixel relative MSE (see the top of the file), noise-corrected as reference_image_error does.
double pixel_rel_mse(const XyzImage& image, const ReferenceImage& ref) {
  double mean = 0.0;
  for (double y : ref.y) mean += y / static_cast<double>(ref.y.size());
  const double floor2 = (0.01 * mean) * (0.01 * mean);
  double sum = 0.0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(ref.width) + static_cast<std::size_t>(x);
      const double d = image.xyz(x, y).y - ref.y[i];
      sum += (d * d - ref.y_variance[i]) / (ref.y[i] * ref.y[i] + floor2);
    }
  return sum / static_cast<double>(ref.y.size());
}

ReferenceImage reference(const Setup& s, const Options& o) {
  const auto& c = *s.description.camera;
  const auto file = o.data / (s.name + "-depth5-" + std::to_string(c.width) + "x" + std::to_string(c.height) + ".exr");
  if (!std::filesystem::exists(file)) {
    std::fprintf(stderr, "%s: rendering the reference (%d spp, independent-lattice) into %s\n", s.name.c_str(),
                 o.reference_spp, file.c_str());
    const Rendered r = render(s, SamplerKind::independent_lattice, o.reference_spp, 1000003, o.threads);
    std::filesystem::create_directories(file.parent_path());
    RenderMetadata meta;
    meta.integrator = "path";
    meta.samples_per_pixel = o.reference_spp;
    write_exr(file, r.film.to_image(), meta);
    std::fprintf(stderr, "%s: reference took %.1f CPU s\n", s.name.c_str(), r.cpu_s);
  }
  return load_reference_image(file);
}

// relMSE, per-pixel relMSE and CPU seconds of one sampler at spp, each the mean over seeds 1..o.seeds.
struct Measured {
  double rel_mse, pixel_rel_mse, cpu_s;
};
Measured measure(const Setup& s, const ReferenceImage& ref, SamplerKind kind, int spp, const Options& o) {
  Measured m{0.0, 0.0, 0.0};
  for (int seed = 1; seed <= o.seeds; ++seed) {
    const Rendered r = render(s, kind, spp, static_cast<std::uint64_t>(seed), o.threads);
    const XyzImage image = r.film.to_image();
    m.rel_mse += reference_image_error(image, ref).rel_mse / o.seeds;
    m.pixel_rel_mse += pixel_rel_mse(image, ref) / o.seeds;
    m.cpu_s += r.cpu_s / o.seeds;
  }
  return m;
}

int run(const Options& o) {
  g_repeat = o.repeat;
  std::printf("%-12s %-20s %5s %9s %12s %12s %12s %14s %14s\n", "scene", "sampler", "spp", "cpu_s", "relMSE",
              "relMSE*spp", "relMSE*cpu_s", "pixel_relMSE", "pix*spp");
  for (const std::string name : {"cornell-box", "materials"}) {
    const Setup s = setup(name, o.size);
    const ReferenceImage ref = reference(s, o);
    std::vector<double> per_sample[2], per_sample_pixel[2], cpu_of[2];
    for (const SamplerKind kind : {SamplerKind::independent_lattice, SamplerKind::owen_sobol}) {
      for (const int spp : o.spp) {
        const auto [rel, pixel, cpu] = measure(s, ref, kind, spp, o);
        per_sample[kind == SamplerKind::owen_sobol].push_back(rel * spp);
        per_sample_pixel[kind == SamplerKind::owen_sobol].push_back(pixel * spp);
        cpu_of[kind == SamplerKind::owen_sobol].push_back(cpu);
        std::printf("%-12s %-20s %5d %9.3f %12.5g %12.5g %12.5g %14.5g %14.5g\n", name.c_str(), to_string(kind).c_str(),
                    spp, cpu, rel, rel * spp, rel * cpu, pixel, pixel * spp);
        std::fflush(stdout);
      }
    }
    for (std::size_t i = 0; i < o.spp.size(); ++i)
      std::printf("%-12s owen-sobol / independent-lattice at %d spp: relMSE %.3f, pixel_relMSE %.3f, CPU s %.3f\n",
                  name.c_str(), o.spp[i], per_sample[1][i] / per_sample[0][i],
                  per_sample_pixel[1][i] / per_sample_pixel[0][i], cpu_of[1][i] / cpu_of[0][i]);
    // Fixed CPU budgets: each sampler's CPU seconds per sample per pixel, measured on a 4-spp render
    // (seed 999, not one of the rows' seeds), sets the spp that spends the budget.
    for (const double budget : o.budgets) {
      double efficiency[2] = {0.0, 0.0}, pixel_efficiency[2] = {0.0, 0.0};
      for (const SamplerKind kind : {SamplerKind::independent_lattice, SamplerKind::owen_sobol}) {
        const double per_spp = render(s, kind, 4, 999, o.threads).cpu_s / 4.0;
        const int spp = std::max(1, static_cast<int>(budget / per_spp + 0.5));
        const auto [rel, pixel, cpu] = measure(s, ref, kind, spp, o);
        efficiency[kind == SamplerKind::owen_sobol] = rel * cpu;
        pixel_efficiency[kind == SamplerKind::owen_sobol] = pixel * cpu;
        std::printf("%-12s %-20s budget %.1f CPU s: %d spp, %.2f CPU s, relMSE %.5g, relMSE*cpu_s %.5g, "
                    "pixel_relMSE*cpu_s %.5g\n",
                    name.c_str(), to_string(kind).c_str(), budget, spp, cpu, rel, rel * cpu, pixel * cpu);
        std::fflush(stdout);
      }
      std::printf("%-12s budget %.1f CPU s: owen-sobol / independent-lattice relMSE*cpu_s %.3f, pixel_relMSE*cpu_s "
                  "%.3f\n",
                  name.c_str(), budget, efficiency[1] / efficiency[0], pixel_efficiency[1] / pixel_efficiency[0]);
    }
  }
  return 0;
}

}  // namespace
}  // namespace candela

int main(int argc, char** argv) {
  try {
    return candela::run(candela::parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "candela_equal_error_bench: %s\n", e.what());
    return 2;
  }
}
