#include "app/render_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "candela/default_scene.h"
#include "imaging/display_pipeline.h"
#include "imaging/exr_writer.h"
#include "imaging/ocio_config.h"
#include "imaging/png_writer.h"
#include "app/integrator_options.h"
#include "integrators/renderer.h"
#include "integrators/unsampled_light_check.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

struct RenderOptions {
  std::string scene;
  std::string output = "candela.exr";
  std::optional<int> spp, threads;
  std::optional<double> time_s;
  std::optional<std::uint64_t> seed;
  std::string spectral;
  std::string preview, display = "sRGB", view = "Standard", ocio_config;
  std::optional<double> exposure_ev;
  std::string light_selection = "power";
  std::string resolution;  // "WxH", overriding the camera's
  IntegratorOptions integrator;
};

// "640x360" -> {640, 360}; throws std::invalid_argument naming the option.
std::pair<int, int> parse_resolution(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0 ||
      w > 65536 || h > 65536)
    throw std::invalid_argument("--resolution: expected WIDTHxHEIGHT with whole numbers in 1..65536, got '" + text +
                                "'");
  return {w, h};
}

// The one piece of process-wide state: the flag a SIGINT sets (a signal
// handler can reach nothing else).
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

int run(const RenderOptions& opt) {
  SceneDescription d = opt.scene.empty() ? parse_scene(kDefaultSceneJson, kDefaultSceneName) : load_scene_file(opt.scene);
  if (!d.camera) throw SceneError(d.file + ": camera: expected a camera to render an image (the scene has none)");
  if (!opt.resolution.empty()) std::tie(d.camera->width, d.camera->height) = parse_resolution(opt.resolution);
  std::optional<SpectralBinning> bins;
  if (!opt.spectral.empty()) bins = SpectralBinning::parse(opt.spectral);
  // Resolve the display pipeline before rendering, so that a bad name fails fast.
  std::optional<DisplayPipeline> display;
  if (!opt.preview.empty()) {
    const auto config = resolve_ocio_config(opt.ocio_config);
    display.emplace(config, opt.display, opt.view,
                    opt.exposure_ev ? Exposure::manual(*opt.exposure_ev) : Exposure::automatic());
  }
  apply_wavelength_option(opt.integrator, d);
  const auto scene = Scene::build(d, opt.light_selection == "uniform" ? LightSelection::uniform : LightSelection::power);
  for (const auto& w : scene->warnings()) std::cerr << "candela render: warning: " << w << "\n";
  const auto& c = *d.camera;
  const PerspectiveCamera camera(c.position, c.look_at, c.up, c.fov_deg, c.width, c.height);
  RenderSettingsResolved settings;
  settings.spp = opt.spp.value_or(d.render.spp);
  settings.tracer.max_depth = d.render.max_depth;
  if (d.render.roulette_threshold)
    settings.tracer.roulette_threshold = static_cast<float>(*d.render.roulette_threshold);
  settings.seed = opt.seed.value_or(d.render.seed);
  settings.threads = opt.threads.value_or(0);
  const IntegratorSettings integrator_settings = resolve_integrator_settings(opt.integrator, d, settings.tracer);
  const IntegratorPlan plan = plan_integrator(*scene, integrator_settings);
  const auto integrator = make_integrator(*scene, integrator_settings, plan);
  std::cerr << "candela render: integrator " << integrator->name() << " (" << plan.reason << ")\n";
  // Light the chosen estimator cannot sample, said before the render, not hidden in it.
  std::vector<std::string> image_warnings;
  if (integrator->name() == "path") image_warnings = check_unsampled_light(*scene, {}, {}).image_warnings;
  for (const auto& w : image_warnings) std::cerr << "candela render: warning: " << w << "\n";
  Film film(c.width, c.height, bins);

  RenderControl control;
  control.cancel = &g_interrupted;
  control.time_limit_s = opt.time_s.value_or(0.0);
  const bool tty = isatty(STDERR_FILENO);
  if (tty) {
    control.progress = [](double done, double seconds) {
      const double eta = done > 0 ? seconds * (1.0 - done) / done : 0.0;
      std::fprintf(stderr, "\rrendering %5.1f %%  %6.1f s elapsed, ETA %6.1f s", 100.0 * done, seconds, eta);
      std::fflush(stderr);
    };
  }
  g_interrupted = false;
  auto previous = std::signal(SIGINT, on_interrupt);
  const RenderStats stats = integrator->render(camera, settings, film, control);
  std::signal(SIGINT, previous);
  if (tty) std::fprintf(stderr, "\n");
  if (stats.stopped_early)
    std::cerr << "candela render: stopped early; writing the " << stats.paths << " paths computed so far\n";

  const XyzImage image = film.to_image();
  // What was traced, not what was asked for: a stopped render has fewer
  // samples (whole passes, and part of the next).
  std::uint64_t min_spp = UINT64_MAX;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) min_spp = std::min(min_spp, film.samples(x, y));
  RenderMetadata meta;
  meta.samples_per_pixel = static_cast<int>(min_spp);
  meta.integrator = integrator->name();
  for (const auto& p : integrator->parameters()) meta.extra["candela.integrator." + p.name] = p.value;
  meta.extra["candela.integratorReason"] = plan.reason;
  meta.extra["candela.stderrMeaning"] =
      integrator->error_meaning() + (film.has_splats() ? "; splatted light is not included" : "") +
      "; 0 where a pixel has fewer than 2 samples (unknown)";
  for (std::size_t i = 0; i < image_warnings.size(); ++i)
    meta.extra["candela.warning" + std::to_string(i)] = image_warnings[i];
  meta.render_time_seconds = stats.seconds;
  meta.seed = settings.seed;
  meta.scene_file = d.file;
  meta.extra["candela.pathsTraced"] = std::to_string(stats.paths);
  meta.extra["candela.nonFiniteSamples"] = std::to_string(film.non_finite_samples());
  if (film.non_finite_samples())
    std::cerr << "candela render: warning: " << film.non_finite_samples()
              << " samples were not finite (NaN or infinite) and were counted as 0: an estimator fault, so the image "
                 "is not to be trusted\n";
  if (stats.rays.shadow_skipped) {
    meta.extra["candela.shadowRaysSkipped"] = std::to_string(stats.rays.shadow_skipped);
    std::cerr << "candela render: shadow photons decided " << stats.rays.shadow_skipped << " of "
              << stats.rays.shadow_skipped + stats.rays.shadow << " next-event visibilities without a shadow ray\n";
  }
  meta.extra["candela.samplesRequested"] = std::to_string(settings.spp);
  meta.extra["candela.stoppedEarly"] = stats.stopped_early ? "true" : "false";
  const auto written = write_exr(opt.output, image, meta);
  if (written.non_finite_values)
    std::cerr << "candela render: warning: " << written.non_finite_values << " non-finite values written as 0\n";
  // The image's error bar in one figure: the median over pixels with Y > 0
  // of the relative standard error of Y.
  std::vector<double> relative;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const double lum = image.xyz(x, y).y;
      // A pixel with fewer than 2 samples has no error estimate (its stderr.Y is 0 for "unknown", not certainty).
      if (lum > 0.0 && std::isfinite(lum) && film.samples(x, y) >= 2) relative.push_back(image.y_standard_error(x, y) / lum);
    }
  if (min_spp < 2) {
    std::cerr << "candela render: relative standard error of Y unknown where a pixel has fewer than 2 samples "
                 "(its stderr.Y is 0 there; render more samples for an error bar)\n";
  }
  if (!relative.empty()) {
    auto mid = relative.begin() + static_cast<std::ptrdiff_t>(relative.size() / 2);
    std::nth_element(relative.begin(), mid, relative.end());
    std::cerr << "candela render: median relative standard error of Y " << 100.0 * *mid << " % (" << relative.size()
              << " lit pixels; per pixel in channel " << kYStandardErrorChannel << ")\n";
  }
  std::cerr << "candela render: wrote " << opt.output << " (" << c.width << "x" << c.height << ", " << min_spp
            << (stats.stopped_early ? "+" : "") << " spp, " << stats.seconds << " s, " << static_cast<double>(stats.paths) / stats.seconds / 1e6
            << " M paths/s)\n";
  if (display) {
    const DisplayOutput out = display->render(image);
    write_png(opt.preview, out.image);
    std::cerr << "candela render: wrote " << opt.preview << " (" << opt.display << " / " << opt.view << ", exposure "
              << out.exposure_ev << " EV)\n";
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to an EXR in absolute units (Y = luminance, cd/m2)");
  cmd->add_option("scene", opt->scene, "Scene file (JSON); default: the built-in Cornell box");
  cmd->add_option("-o,--output", opt->output, "Output EXR (32-bit float: X Y Z, R G B, stderr.Y, spectral S0.*)")
      ->capture_default_str();
  cmd->add_option("--spp", opt->spp, "Samples per pixel (overrides the scene); photon: passes, each with its own photon maps")->check(CLI::PositiveNumber);
  cmd->add_option("--time", opt->time_s, "Stop after this many seconds, keeping the samples so far")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", opt->threads, "Worker threads (default: all cores)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opt->seed, "Random seed (overrides the scene)");
  cmd->add_option("--resolution", opt->resolution,
                  "Image size WIDTHxHEIGHT, e.g. 640x360 (overrides the scene; the vertical field of view is kept)");
  cmd->add_option("--spectral", opt->spectral, "Spectral layer binning start:end:step in nm, e.g. 380:780:10");
  cmd->add_option("--preview", opt->preview, "Also write a display-referred PNG through OpenColorIO");
  cmd->add_option("--display", opt->display, "OCIO display for the preview")->capture_default_str();
  cmd->add_option("--view", opt->view, "OCIO view for the preview")->capture_default_str();
  cmd->add_option("--exposure", opt->exposure_ev, "Preview exposure in EV (default: automatic)");
  cmd->add_option("--light-selection", opt->light_selection,
                  "Next-event light choice: power (proportional to radiant power) or uniform")
      ->check(CLI::IsMember({"power", "uniform"}))
      ->capture_default_str();
  add_integrator_options(*cmd, opt->integrator);
  cmd->add_option("--ocio-config", opt->ocio_config, "OCIO config (default: $OCIO, else Candela's own)");
  cmd->callback([opt, &exit_code] {
    try {
      exit_code = run(*opt);
    } catch (const SceneError& e) {
      std::cerr << "candela render: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << "candela render: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::exception& e) {
      std::cerr << "candela render: " << e.what() << "\n";
      exit_code = 1;
    }
  });
}

}  // namespace candela
