#include "app/render_command.h"

#include <unistd.h>

#include <algorithm>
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
#include "imaging/firefly_statistics.h"
#include "imaging/ocio_config.h"
#include "imaging/png_writer.h"
#include "app/false_colour_option.h"
#include "app/fraction_progress.h"
#include "app/light_selection_option.h"
#include "app/integrator_options.h"
#include "app/memory_check.h"
#include "app/numeric_option.h"
#include "app/stop_signals.h"
#include "app/part_option.h"
#include "integrators/renderer.h"
#include "integrators/scene_camera.h"
#include "integrators/sppm_integrator.h"
#include "integrators/unsampled_light_check.h"
#include "scenes/gltf_default_scene.h"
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
  std::string part;        // "k/N": a share of a split run (part_option.h)
  IntegratorOptions integrator;
  FalseColourRequest false_colour;
};

// "640x360" -> {640, 360}; throws std::invalid_argument naming the option.
std::pair<int, int> parse_resolution(const std::string& text) {
  // Digits only (at most 5 each, so no overflow), then the range.
  const auto whole = [](const std::string& digits) {
    if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
    return std::stoi(digits);
  };
  const auto at = text.find_first_of("xX");
  const int w = at == std::string::npos ? 0 : whole(text.substr(0, at));
  const int h = at == std::string::npos ? 0 : whole(text.substr(at + 1));
  if (w < 1 || h < 1 || w > 65536 || h > 65536)
    throw std::invalid_argument("--resolution: expected WIDTHxHEIGHT with whole numbers in 1..65536, got '" + text +
                                "'");
  return {w, h};
}

// The memory the film and the image made from it need.
MemoryNeed film_memory(int width, int height, const std::optional<SpectralBinning>& bins) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  const std::size_t nb = bins ? bins->bin_count() : 0;
  const std::uint64_t per_pixel = Film::bytes_per_pixel(nb);
  return {"the film", pixels * per_pixel,
          std::to_string(width) + "x" + std::to_string(height) + " pixels x " + std::to_string(per_pixel) + " B" +
              (nb ? ": " + std::to_string(nb) + " spectral bins" : ""),
          nb ? "--resolution or --spectral" : "--resolution"};
}

// The memory the render's largest allocations need: the film (and its image) and the integrator's per-pass
// working set.
std::vector<MemoryNeed> render_memory(int width, int height, const std::optional<SpectralBinning>& bins,
                                      const IntegratorSettings& settings, const IntegratorPlan& plan) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  const std::string size = std::to_string(width) + "x" + std::to_string(height) + " pixels";
  std::vector<MemoryNeed> needs{film_memory(width, height, bins)};
  needs.push_back(photon_maps_memory(settings, plan));
  if (plan.kind == IntegratorKind::sppm)
    needs.push_back({"the visible points", pixels * SppmIntegrator::image_bytes_per_pixel(),
                     size + " x " + std::to_string(SppmIntegrator::image_bytes_per_pixel()) + " B", "--resolution"});
  return needs;
}

const char* stop_reason(int signal) { return signal == SIGTERM ? " (SIGTERM)" : " (SIGINT)"; }

int run(const RenderOptions& opt, const StopSignals& signals) {
  const std::optional<PartSpec> part = opt.part.empty() ? std::nullopt : std::optional<PartSpec>(parse_part(opt.part));
  const std::optional<FalseColourPlan> false_colour = plan_false_colour(opt.false_colour);
  if (false_colour && part)
    throw std::invalid_argument("--false-colour: not with --part (a part holds a share of the samples; make the "
                                "picture from a whole run)");
  GltfSceneOptions gltf;  // a .gltf or .glb rendered directly frames its default camera for this size
  if (!opt.resolution.empty()) gltf.resolution = parse_resolution(opt.resolution);
  SceneDescription d =
      opt.scene.empty() ? parse_scene(kDefaultSceneJson, kDefaultSceneName) : load_scene_or_gltf(opt.scene, gltf);
  if (!d.camera) throw SceneError(d.file + ": camera: expected a camera to render an image (the scene has none)");
  if (gltf.resolution) std::tie(d.camera->width, d.camera->height) = *gltf.resolution;
  for (const auto& s : d.defaults) std::cerr << "candela render: " << s.text << "\n";
  std::optional<SpectralBinning> bins;
  if (!opt.spectral.empty()) {
    try {
      bins = SpectralBinning::parse(opt.spectral);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--spectral: ") + e.what());
    }
  }
  // Resolve the display pipeline before rendering, so that a bad name fails fast.
  // The film alone, before the scene is built (which may take a while); with the integrator's needs below.
  check_memory({film_memory(d.camera->width, d.camera->height, bins)}, available_memory_bytes(), "this render");
  std::optional<DisplayPipeline> display;
  if (!opt.preview.empty()) {
    const auto config = resolve_ocio_config(opt.ocio_config);
    display.emplace(config, opt.display, opt.view,
                    opt.exposure_ev ? Exposure::manual(*opt.exposure_ev) : Exposure::automatic());
  }
  apply_wavelength_option(opt.integrator, d);
  const auto scene = Scene::build(d, parse_light_selection(opt.light_selection));
  for (const auto& w : scene->warnings()) std::cerr << "candela render: warning: " << w << "\n";
  const auto& c = *d.camera;
  const Camera camera = [&] {
    try {
      return scene_camera(c);
    } catch (const std::invalid_argument& e) {  // the loader rejects these with the key; this names the file
      throw SceneError(d.file + ": " + e.what());
    }
  }();
  RenderSettingsResolved settings;
  settings.spp = opt.spp.value_or(d.render.spp);
  settings.tracer.max_depth = d.render.max_depth;
  if (d.render.roulette_threshold)
    settings.tracer.roulette_threshold = static_cast<float>(*d.render.roulette_threshold);
  settings.seed = opt.seed.value_or(d.render.seed);
  settings.threads = opt.threads.value_or(0);
  const IntegratorSettings integrator_settings = resolve_integrator_settings(opt.integrator, d, settings.tracer);
  settings.tracer.sampler = integrator_settings.path.sampler;
  const IntegratorPlan plan = plan_integrator(*scene, integrator_settings);
  const auto integrator = make_integrator(*scene, integrator_settings, plan);
  std::cerr << "candela render: integrator " << integrator->name() << " (" << plan.reason << ")";
  if (integrator->name() == "path") std::cerr << ", sampler " << to_string(settings.tracer.sampler);
  std::cerr << "\n";
  // A part of a split run renders its share of the samples (part_option.h).
  const std::uint64_t total_spp = static_cast<std::uint64_t>(settings.spp);
  SampleRange part_range{0, total_spp};
  if (part) {
    part_range = part_samples(*part, total_spp, "sample per pixel");
    settings.first_sample = static_cast<int>(part_range.begin);
    settings.spp = static_cast<int>(part_range.end);
    std::cerr << "candela render: part " << part->text() << ": samples " << part_range.begin << " to "
              << part_range.end << " of " << total_spp << " per pixel\n";
  }
  // Light the chosen estimator cannot sample, said before the render, not hidden in it.
  std::vector<std::string> image_warnings;
  if (integrator->name() == "path") image_warnings = check_unsampled_light(*scene, {}, {}).image_warnings;
  for (const auto& w : image_warnings) std::cerr << "candela render: warning: " << w << "\n";
  check_memory(render_memory(c.width, c.height, bins, integrator_settings, plan), available_memory_bytes(), "this render");
  Film film(c.width, c.height, bins);

  RenderControl control;
  control.cancel = signals.stop_flag();
  control.time_limit_s = opt.time_s.value_or(0.0);
  const bool tty = isatty(STDERR_FILENO);
  if (tty) control.progress = fraction_progress("rendering");
  const RenderStats stats = integrator->render(camera, settings, film, control);
  if (tty) std::fprintf(stderr, "\n");
  if (stats.stopped_early)
    std::cerr << "candela render: stopped early" << (signals.received() ? stop_reason(signals.received()) : " (time limit)")
              << "; writing the " << stats.paths << " paths computed so far\n";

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
      "; -1 where a pixel has fewer than 2 samples (unknown)";
  if (integrator->name() == "path") {
    meta.extra["candela.sampler"] = to_string(settings.tracer.sampler);
    if (settings.tracer.sampler == SamplerKind::owen_sobol)
      meta.extra["candela.stderrMeaning"] += "; computed as if the samples were independent, which Owen-scrambled "
                                             "Sobol' samples are not: the error of the mean is usually smaller";
  }
  for (std::size_t i = 0; i < image_warnings.size(); ++i)
    meta.extra["candela.warning" + std::to_string(i)] = image_warnings[i];
  meta.render_time_seconds = stats.seconds;
  meta.seed = settings.seed;
  meta.scene_file = d.file;
  for (const auto& s : d.defaults) meta.extra[s.attribute] = s.text;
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
  // Firefly statistics of the film's pixel luminances (Y), so that a heavier estimator tail shows as a number.
  std::vector<double> luminance;
  luminance.reserve(static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height));
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) luminance.push_back(image.xyz(x, y).y);
  const FireflyStatistics fireflies = firefly_statistics(luminance);
  meta.extra["candela.fireflyMaxOverMedian"] = firefly_ratio_text(fireflies.max_over_median);
  meta.extra["candela.fireflyP999OverMedian"] = firefly_ratio_text(fireflies.p999_over_median);
  meta.extra["candela.fireflyMedianY"] = firefly_ratio_text(fireflies.median);
  std::cerr << "candela render: firefly statistics: max / median Y " << firefly_ratio_text(fireflies.max_over_median)
            << ", 99.9th percentile / median " << firefly_ratio_text(fireflies.p999_over_median) << " (median Y "
            << fireflies.median << " cd/m2, max " << fireflies.max << " cd/m2)\n";
  meta.extra["candela.samplesRequested"] = std::to_string(settings.spp);
  meta.extra["candela.stoppedEarly"] = stats.stopped_early ? "true" : "false";
  std::vector<ExrExtraChannel> part_layers;
  if (part) {
    add_part_metadata(meta, *part, part_range, total_spp, scene_content_hash(opt.scene, kDefaultSceneJson),
                      render_part_settings(*integrator, settings, total_spp, c.width, c.height,
                                           bins ? bins->to_string() : "", opt.light_selection));
    part_layers = part_channels(film);
  }
  const auto written = [&] {
    const StopSignals::Writing writing;  // a second signal now waits for the file to be complete
    return write_exr(opt.output, image, meta, part_layers);
  }();
  if (written.non_finite_values)
    std::cerr << "candela render: warning: " << written.non_finite_values << " non-finite values written as 0\n";
  // The image's error bar in one figure: the median over pixels with Y > 0
  // of the relative standard error of Y.
  std::vector<double> relative;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const double lum = image.xyz(x, y).y;
      // A pixel with fewer than 2 samples has no error estimate (its stderr.Y is -1: unknown).
      if (lum > 0.0 && std::isfinite(lum) && film.samples(x, y) >= 2) relative.push_back(image.y_standard_error(x, y) / lum);
    }
  if (min_spp < 2) {
    std::cerr << "candela render: relative standard error of Y unknown where a pixel has fewer than 2 samples "
                 "(its stderr.Y is -1 there; render more samples for an error bar)\n";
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
    {
      const StopSignals::Writing writing;
      write_png(opt.preview, out.image);
    }
    std::cerr << "candela render: wrote " << opt.preview << " (" << opt.display << " / " << opt.view << ", exposure "
              << out.exposure_ev << " EV)\n";
  }
  if (false_colour)
    write_false_colour(*false_colour, *scene, d, camera, image, settings, static_cast<int>(min_spp), stats.stopped_early,
                       signals.stop_flag());
  return signals.exit_code(0);
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to an EXR in absolute units (Y = luminance, cd/m2)");
  cmd->add_option("scene", opt->scene, "Scene file (JSON), or a glTF model (.gltf, .glb) rendered with its own or a default camera and light; default: the built-in Cornell box");
  cmd->add_option("-o,--output", opt->output, "Output EXR (32-bit float: X Y Z, R G B, stderr.Y, spectral S0.*)")
      ->capture_default_str();
  cmd->add_option("--spp", opt->spp, "Samples per pixel (overrides the scene); photon: passes, each with its own photon maps")
      ->check(integer_in(1, 1 << 24));
  cmd->add_option("--time", opt->time_s, "Stop after this many seconds, keeping the samples so far")
      ->check(number_in(0.0, 1e9, true));
  cmd->add_option("--threads", opt->threads, "Worker threads (default: all cores)")->check(integer_in(1, 4096));
  cmd->add_option("--seed", opt->seed, "Random seed (overrides the scene)")->check(unsigned_in(0, UINT64_MAX));
  cmd->add_option("--resolution", opt->resolution,
                  "Image size WIDTHxHEIGHT, e.g. 640x360 (overrides the scene; the vertical field of view is kept)");
  cmd->add_option("--spectral", opt->spectral, "Spectral layer binning start:end:step in nm, e.g. 380:780:10");
  cmd->add_option("--preview", opt->preview, "Also write a display-referred PNG through OpenColorIO");
  cmd->add_option("--display", opt->display, "OCIO display for the preview")->capture_default_str();
  cmd->add_option("--view", opt->view, "OCIO view for the preview")->capture_default_str();
  cmd->add_option("--exposure", opt->exposure_ev, "Preview exposure in EV (default: automatic)")->check(number_in(-64.0, 64.0));
  add_light_selection_option(*cmd, opt->light_selection);
  add_integrator_options(*cmd, opt->integrator);
  add_false_colour_options(*cmd, opt->false_colour);
  cmd->add_option("--part", opt->part,
                  "Render part k/N (k 0-based) of a run split into N: its share of the samples, with the counts "
                  "`candela merge` needs");
  cmd->add_option("--ocio-config", opt->ocio_config, "OCIO config (default: $OCIO, else Candela's own)");
  cmd->callback([opt, &exit_code] {
    try {
      const StopSignals signals;  // from here on SIGINT and SIGTERM stop the render and keep its work
      exit_code = run(*opt, signals);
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
