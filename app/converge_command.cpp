#include "app/converge_command.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "app/integrator_options.h"
#include "app/light_selection_option.h"
#include "app/reference_image_error.h"
#include "app/resolution_option.h"
#include "imaging/atomic_file.h"
#include "integrators/integrator_plan.h"
#include "integrators/renderer.h"
#include "integrators/scene_camera.h"
#include "integrators/unsampled_light_check.h"
#include "scenes/scene_error.h"
#include "scenes/gltf_default_scene.h"
#include "scenes/scene_loader.h"

extern char** environ;

namespace candela {
namespace {

struct ConvergeOptions {
  std::string scene;
  std::string integrators = "path,photon,sppm";
  std::string time_text = "10";  // parsed here, so that a bad value is one line naming the option
  std::string csv, plot, reference, resolution;
  std::uint64_t seed = 0;
  int threads = 0;
  std::string light_selection = "power";  // next-event estimation of the image runs (probes sample every light)
  IntegratorOptions integrator;  // the photon and sppm parameters, for every run that uses them
};

// Ctrl-C sets both; a run's own budget sets only g_stop (which the integrators watch).
std::atomic<bool> g_stop{false};
std::atomic<bool> g_interrupted{false};
extern "C" void on_converge_interrupt(int) {
  g_interrupted = true;
  g_stop = true;
}

struct Row {
  std::string integrator;
  double time_s = 0.0;
  std::uint64_t samples = 0;
  std::string probe;
  std::optional<double> value, std_error, reference;
};

constexpr const char* kHeader = "integrator,time_s,samples,probe,value,std_error,reference,rel_error";

std::string csv_number(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return "";
  std::ostringstream s;
  s << std::setprecision(10) << *v;
  return s.str();
}

std::string csv_of(const std::vector<Row>& rows) {
  std::ostringstream s;
  s << kHeader << "\n";
  for (const Row& r : rows) {
    std::optional<double> rel;
    if (r.value && r.reference && *r.reference > 0.0) rel = std::abs(*r.value - *r.reference) / *r.reference;
    s << r.integrator << "," << csv_number(r.time_s) << "," << r.samples << "," << r.probe << "," << csv_number(r.value)
      << "," << csv_number(r.std_error) << "," << csv_number(r.reference) << "," << csv_number(rel) << "\n";
  }
  return s.str();
}

double parse_time(const std::string& text) {
  std::size_t used = 0;
  double t = 0.0;
  try {
    t = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(t) || !(t > 0.0))
    throw std::invalid_argument("--time: expected a positive number of seconds, got '" + text + "'");
  return t;
}

std::vector<std::string> parse_integrators(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream s(text);
  std::string name;
  while (std::getline(s, name, ',')) {
    if (name != "path" && name != "photon" && name != "sppm")
      throw std::invalid_argument("--integrators: unknown integrator '" + name + "' (expected a comma-separated list of path, photon, sppm)");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw std::invalid_argument("--integrators: '" + name + "' is listed twice");
    names.push_back(name);
  }
  if (names.empty() || text.back() == ',')
    throw std::invalid_argument("--integrators: expected a comma-separated list of path, photon, sppm, got '" + text + "'");
  return names;
}

// The checkpoints of a growing run: about sqrt(2) apart (1, 2, 3, 4, 6, 8, 11, 16, 23, 32, ...). The first one
// above n.
std::uint64_t next_checkpoint(std::uint64_t n) {
  for (int k = 0;; ++k) {
    const auto c = static_cast<std::uint64_t>(std::llround(std::pow(2.0, 0.5 * k)));
    if (c > n) return c;
  }
}

// Stops a run once its next step would end past the budget: the step's time is predicted from the last
// one's time per sample, times the samples the next step adds.
struct Budget {
  double limit_s = 0.0;
  double last_time_s = 0.0;
  std::uint64_t last_samples = 0;
  void step(double elapsed_s, std::uint64_t samples, std::uint64_t next_step_samples) {
    if (samples > last_samples) {
      const double per_sample = (elapsed_s - last_time_s) / static_cast<double>(samples - last_samples);
      if (elapsed_s + per_sample * static_cast<double>(next_step_samples) > limit_s) g_stop = true;
    }
    last_time_s = elapsed_s, last_samples = samples;
  }
};

void progress_line(bool tty, const std::string& integrator, const char* what, double elapsed, double limit,
                   std::uint64_t samples, const std::string& error) {
  if (!tty) return;
  std::fprintf(stderr, "\rconverge: %s %s %6.1f / %.1f s, %llu samples, %s      ", integrator.c_str(), what, elapsed,
               limit, static_cast<unsigned long long>(samples), error.c_str());
  std::fflush(stderr);
}

struct Context {
  const ConvergeOptions& opt;
  const SceneDescription& d;
  const Scene& scene;
  double limit_s;
  bool tty;
  std::vector<Row>& rows;
};

// Probe rows: one growing run, its rounds (path) or passes (photon, sppm) at the checkpoints.
void converge_probes(const Context& c, const std::string& name, const Integrator& integrator) {
  const bool passes = name != "path";
  ProbeRunSettings s;
  s.samples = s.max_samples = passes ? (1ull << 30) : (1ull << 40);
  s.time_limit_s = c.limit_s;
  s.seed = c.opt.seed;
  s.threads = c.opt.threads;
  s.tracer.max_depth = c.d.render.max_depth;
  if (c.d.render.roulette_threshold) s.tracer.roulette_threshold = static_cast<float>(*c.d.render.roulette_threshold);
  s.cancel = &g_stop;
  // Light the path tracer cannot reach: the probe's standard error says nothing about it, so it is left empty.
  std::vector<bool> unreachable(c.d.probes.size(), false);
  if (!passes) {
    const UnsampledLightReport report = check_unsampled_light(c.scene, c.d.probes, {});
    for (std::size_t i = 0; i < report.probe_warnings.size() && i < unreachable.size(); ++i)
      for (const auto& w : report.probe_warnings[i]) {
        unreachable[i] = true;
        std::cerr << "candela converge: warning: path: probe " << c.d.probes[i].name << ": " << w << "\n";
      }
  }
  Budget budget{c.limit_s};
  std::uint64_t next = 1;
  std::vector<Row> pending;
  s.on_round = [&](const ProbeProgress& p, const ProbeRun& so_far) {
    std::uint64_t n = 0;
    pending.clear();
    double worst = 0.0;
    for (std::size_t i = 0; i < so_far.probes.size(); ++i) {
      const ProbeResult& r = so_far.probes[i];
      for (std::size_t k = 0; k < r.points.size(); ++k) {
        const RunningStatistics& st = r.points[k].photopic;
        n = st.count();
        Row row{name, p.elapsed_s, n, r.points.size() > 1 ? r.probe->name + "[" + std::to_string(k) + "]" : r.probe->name,
                st.mean(), std::nullopt, r.probe->reference};
        if (n >= 2 && !unreachable[i]) row.std_error = st.standard_error();
        if (row.reference && *row.reference > 0.0) worst = std::max(worst, std::abs(st.mean() - *row.reference) / *row.reference);
        pending.push_back(row);
      }
    }
    if (n >= next) {
      c.rows.insert(c.rows.end(), pending.begin(), pending.end());
      pending.clear();
      next = next_checkpoint(n);
    }
    std::ostringstream e;
    e << "relative error " << std::setprecision(3) << 100.0 * worst << " %";
    progress_line(c.tty, name, "probes", p.elapsed_s, c.limit_s, n, e.str());
    // A path round doubles the samples; a pass adds one.
    budget.step(p.elapsed_s, n, passes ? 1 : n);
  };
  integrator.measure(c.d.probes, s);
  c.rows.insert(c.rows.end(), pending.begin(), pending.end());  // the last state, if it fell between checkpoints
  if (c.tty) std::fprintf(stderr, "\n");
}

// Image rows: one growing render, compared with the reference after the passes that reach a checkpoint.
void converge_image(const Context& c, const std::string& name, const Integrator& integrator, const ReferenceImage& ref) {
  const auto& cam = *c.d.camera;
  const Camera camera = scene_camera(cam);
  RenderSettingsResolved settings;
  settings.spp = 1 << 30;
  settings.tracer.max_depth = c.d.render.max_depth;
  if (c.d.render.roulette_threshold) settings.tracer.roulette_threshold = static_cast<float>(*c.d.render.roulette_threshold);
  settings.seed = c.opt.seed;
  settings.threads = c.opt.threads;
  if (name == "path")
    for (const auto& w : check_unsampled_light(c.scene, {}, {}).image_warnings)
      std::cerr << "candela converge: warning: path: " << w << "\n";
  Film film(cam.width, cam.height);
  RenderControl control;
  control.cancel = &g_stop;
  control.time_limit_s = c.limit_s;
  Budget budget{c.limit_s};
  std::uint64_t next = 1;
  double overhead = 0.0;  // seconds spent comparing images, not rendering: left out of time_s
  bool warned_noise = false;
  control.progress = [&](double done, double seconds) {
    if (g_stop) return;  // the pass may have been cut short: its image is not a checkpoint
    const auto n = static_cast<std::uint64_t>(std::llround(done * settings.spp));
    const double t = seconds - overhead;
    if (n >= next) {
      const auto t0 = std::chrono::steady_clock::now();
      const ReferenceImageError e = reference_image_error(film.to_image(), ref);
      Row rel{name, t, n, "image:relMSE", e.rel_mse, e.rel_mse_std_error, std::nullopt};
      Row rmse{name, t, n, "image:rmse_Y", std::nullopt, std::nullopt, std::nullopt};
      if (e.mse > 0.0) {
        rmse.value = std::sqrt(e.mse);
        rmse.std_error = e.rel_mse_std_error * (e.mse / e.rel_mse) / (2.0 * std::sqrt(e.mse));  // delta method
      }
      c.rows.push_back(rel);
      c.rows.push_back(rmse);
      if (e.reference_share > 0.5 && !warned_noise) {
        warned_noise = true;
        std::cerr << "candela converge: warning: " << name << " after " << n << " samples: the reference's own noise is "
                  << std::setprecision(2) << 100.0 * e.reference_share
                  << " % of the raw squared error; later figures rest mostly on the correction (render a deeper reference)\n";
      }
      next = next_checkpoint(n);
      overhead += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::ostringstream s;
      s << "relative RMS error " << std::setprecision(3) << 100.0 * std::sqrt(std::max(0.0, e.rel_mse)) << " %";
      progress_line(c.tty, name, "image", t, c.limit_s, n, s.str());
    }
    // The path tracer's passes after the first are 4 samples per pixel; photon and sppm passes are one.
    budget.step(seconds, n, name == "path" ? 4 : 1);
  };
  integrator.render(camera, settings, film, control);
  if (c.tty) std::fprintf(stderr, "\n");
}

std::filesystem::path plot_script() {
  if (const char* s = std::getenv("CANDELA_PLOT_SCRIPT")) return s;
  return std::filesystem::path(CANDELA_SCRIPTS_DIR) / "plot-convergence";
}

// Runs scripts/plot-convergence CSV PNG; its exit status.
int run_plot(const std::string& csv, const std::string& png) {
  const std::string script = plot_script().string();
  std::vector<std::string> args{script, csv, png};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, script.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

int run(const ConvergeOptions& opt) {
  const double limit = parse_time(opt.time_text);
  const std::vector<std::string> names = parse_integrators(opt.integrators);
  if (opt.csv.empty()) throw std::invalid_argument("--csv: expected the output CSV file");
  if (!opt.integrator.integrator.empty())
    throw std::invalid_argument("--integrator: converge compares several; name them with --integrators path,photon,sppm");
  SceneDescription d = load_scene_or_gltf(opt.scene);
  apply_wavelength_option(opt.integrator, d);
  std::optional<ReferenceImage> ref;
  if (!opt.reference.empty()) {
    if (!d.camera) throw SceneError(d.file + ": camera: expected a camera to compare images with --reference");
    if (!opt.resolution.empty()) std::tie(d.camera->width, d.camera->height) = parse_resolution_option(opt.resolution);
    ref = load_reference_image(opt.reference);
    if (ref->width != d.camera->width || ref->height != d.camera->height)
      throw std::invalid_argument("--reference " + ref->file + ": the reference is " + std::to_string(ref->width) + "x" +
                                  std::to_string(ref->height) + ", expected the camera's " +
                                  std::to_string(d.camera->width) + "x" + std::to_string(d.camera->height) +
                                  " (render it from the same scene, or pass --resolution WxH)");
    double noise = 0.0, square = 0.0;
    for (std::size_t i = 0; i < ref->y.size(); ++i) noise += ref->y_variance[i], square += ref->y[i] * ref->y[i];
    if (square > 0.0)
      std::cerr << "candela converge: the reference's own noise: relMSE " << std::setprecision(3) << noise / square
                << " (a relative RMS error of " << 100.0 * std::sqrt(noise / square)
                << " %), subtracted from every image row; figures well below it rest on that correction\n";
  } else {
    if (!opt.resolution.empty()) throw std::invalid_argument("--resolution: only with --reference (an image comparison)");
    if (d.probes.empty())
      throw SceneError(d.file + ": probes: expected at least one probe (or pass --reference for an image comparison)");
    bool any = false;
    for (const auto& p : d.probes) any = any || p.reference.has_value();
    if (!any)
      std::cerr << "candela converge: warning: no probe has a \"reference\": rows carry values and standard errors, "
                   "but no rel_error\n";
  }
  const auto scene = Scene::build(d, parse_light_selection(opt.light_selection));
  for (const auto& w : scene->warnings()) std::cerr << "candela converge: warning: " << w << "\n";

  std::vector<Row> rows;
  const Context c{opt, d, *scene, limit, static_cast<bool>(isatty(STDERR_FILENO)), rows};
  g_stop = false;
  g_interrupted = false;
  auto previous = std::signal(SIGINT, on_converge_interrupt);
  for (const std::string& name : names) {
    if (g_interrupted) break;
    IntegratorOptions io = opt.integrator;
    io.integrator = name;
    const IntegratorSettings settings = resolve_integrator_settings(io, d, PathTracerSettings{.max_depth = d.render.max_depth});
    const IntegratorPlan plan = plan_integrator(*scene, settings);
    const auto integrator = make_integrator(*scene, settings, plan);
    std::cerr << "candela converge: " << name << " (" << plan.reason << "), up to " << limit << " s\n";
    g_stop = false;
    if (ref) converge_image(c, name, *integrator, *ref);
    else converge_probes(c, name, *integrator);
  }
  std::signal(SIGINT, previous);
  if (g_interrupted) std::cerr << "candela converge: interrupted; writing the checkpoints computed so far\n";
  write_file_atomically(opt.csv, "CSV", [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << csv_of(rows);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + opt.csv);
  });
  std::cerr << "candela converge: wrote " << opt.csv << " (" << rows.size() << " rows)\n";
  if (!opt.plot.empty()) {
    const int rc = run_plot(opt.csv, opt.plot);
    if (rc != 0) {
      std::cerr << "candela converge: --plot: " << plot_script().string() << " failed (exit " << rc << "); "
                << opt.csv << " is complete: plot it with scripts/plot-convergence " << opt.csv << " " << opt.plot << "\n";
      return 1;
    }
    std::cerr << "candela converge: wrote " << opt.plot << "\n";
  }
  return 0;  // as measure and render: an interrupted run still wrote what it computed
}

}  // namespace

void add_converge_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ConvergeOptions>();
  CLI::App* cmd = app.add_subcommand("converge", "Error against run time: each integrator's estimates at growing budgets against a reference");
  cmd->add_option("scene", opt->scene, "Scene file (JSON): probes with \"reference\" values, or a camera for --reference")->required();
  cmd->add_option("--integrators", opt->integrators, "Comma-separated integrators to compare (path, photon, sppm)")->capture_default_str();
  cmd->add_option("--time", opt->time_text, "Seconds of wall time per integrator")->capture_default_str();
  cmd->add_option("--csv", opt->csv, "Write the checkpoints as CSV: " + std::string(kHeader))->required();
  cmd->add_option("--plot", opt->plot, "Also plot the CSV as a log-log PNG (scripts/plot-convergence, gnuplot)");
  cmd->add_option("--reference", opt->reference, "Compare images with this deep reference render (an EXR from candela render)");
  cmd->add_option("--resolution", opt->resolution, "With --reference: image size WIDTHxHEIGHT (overrides the scene's camera)");
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str();
  add_light_selection_option(*cmd, opt->light_selection);
  cmd->add_option("--threads", opt->threads, "Worker threads (default: all cores)")->check(CLI::PositiveNumber);
  add_integrator_options(*cmd, opt->integrator);
  cmd->callback([opt, &exit_code] {
    try {
      exit_code = run(*opt);
    } catch (const SceneError& e) {
      std::cerr << "candela converge: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << "candela converge: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::exception& e) {
      std::cerr << "candela converge: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace candela
