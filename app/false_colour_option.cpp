#include "app/false_colour_option.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <iostream>
#include <map>
#include <stdexcept>
#include <unistd.h>

#include "app/fraction_progress.h"
#include "app/numeric_option.h"
#include "app/stop_signals.h"
#include "imaging/false_colour_range.h"
#include "imaging/false_colour_view.h"
#include "imaging/png_writer.h"
#include "integrators/illuminance_image.h"
#include "integrators/probe_runner.h"
#include "spectral/finite_number.h"

namespace candela {

void add_false_colour_options(CLI::App& cmd, FalseColourRequest& r) {
  cmd.add_option("--false-colour", r.target,
                 "QUANTITY OUT.png: also write a false-colour PNG of the view, QUANTITY luminance (cd/m2, the "
                 "image's Y) or illuminance (lx reaching the surface seen through each pixel, estimated with the "
                 "render's samples per pixel), with iso-lines and a legend")
      ->expected(2);
  cmd.add_option("--false-colour-scale", r.scale, "linear or log")
      ->check(CLI::IsMember({"linear", "log"}))
      ->capture_default_str();
  cmd.add_option("--false-colour-range", r.range,
                 "MIN:MAX of the legend in the quantity's unit (default: automatic, 0 or 4 decades below the "
                 "largest value up to it)");
  cmd.add_option("--false-colour-steps", r.steps, "Legend steps (and iso-lines between them)")
      ->check(integer_in(1, 64))
      ->capture_default_str();
  cmd.add_flag("--overlay-probes", r.overlay_probes,
               "Draw the scene's probes of the false-colour quantity (illuminance points and grids, or luminance "
               "probes) on the picture, each labelled with its value");
  cmd.add_option("--overlay-probe-samples", r.overlay_samples, "Samples per probe point for --overlay-probes")
      ->check(integer_in(1, 1 << 24))
      ->capture_default_str();
}

std::optional<FalseColourPlan> plan_false_colour(const FalseColourRequest& r) {
  if (r.target.empty()) {
    if (!r.range.empty() || r.overlay_probes)
      throw std::invalid_argument("--false-colour-range and --overlay-probes need --false-colour QUANTITY OUT.png");
    return std::nullopt;
  }
  FalseColourPlan plan;
  if (r.target.size() != 2) throw std::invalid_argument("--false-colour: expected QUANTITY OUT.png");
  if (r.target[0] == "luminance")
    plan.quantity = FalseColourPlan::Quantity::luminance;
  else if (r.target[0] == "illuminance")
    plan.quantity = FalseColourPlan::Quantity::illuminance;
  else
    throw std::invalid_argument("--false-colour: expected the quantity luminance or illuminance, got '" +
                                r.target[0] + "'");
  plan.output = r.target[1];
  if (plan.output.empty()) throw std::invalid_argument("--false-colour: expected an output PNG path after the quantity");
  plan.scale = r.scale == "log" ? FalseColourScale::logarithmic : FalseColourScale::linear;
  plan.steps = r.steps;
  plan.overlay_probes = r.overlay_probes;
  plan.overlay_samples = r.overlay_samples;
  if (!r.range.empty()) {
    const auto colon = r.range.find(':');
    if (colon == std::string::npos) throw std::invalid_argument("--false-colour-range: expected MIN:MAX, got '" + r.range + "'");
    try {
      const double lo = parse_finite_number(r.range.substr(0, colon), "MIN");
      const double hi = parse_finite_number(r.range.substr(colon + 1), "MAX");
      plan.range = {lo, hi};
      (void)FalseColourRange(plan.scale, lo, hi, plan.steps);  // the same checks as the picture's
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--false-colour-range: ") + e.what());
    }
  }
  return plan;
}

void write_false_colour(const FalseColourPlan& plan, const Scene& scene, const SceneDescription& d,
                        const Camera& camera, const XyzImage& image, const RenderSettingsResolved& settings,
                        int samples_per_pixel, bool render_stopped_early, const std::atomic<bool>* cancel) {
  const int w = camera.width(), h = camera.height();
  const bool lux = plan.quantity == FalseColourPlan::Quantity::illuminance;
  const auto stopped = [&] { return cancel && cancel->load(); };
  if (lux && stopped()) {
    std::cerr << "candela render: stopped: no illuminance false-colour picture written (it takes samples of its own)\n";
    return;
  }
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  std::map<std::string, std::string> text;
  bool stopped_early = false;  // the picture's own work (illuminance, overlay probes)
  if (lux) {
    IlluminanceImageSettings is;
    is.samples = std::max(1, samples_per_pixel);
    is.seed = settings.seed;
    is.threads = settings.threads;
    is.tracer.max_depth = settings.tracer.max_depth;
    std::cerr << "candela render: illuminance for the false-colour picture: " << is.samples
              << " samples per pixel (the render's)\n";
    RenderControl control;
    control.cancel = cancel;
    const bool tty = isatty(STDERR_FILENO);
    if (tty) control.progress = fraction_progress("illuminance");
    const IlluminanceImage e = render_illuminance_image(scene, camera, is, control);
    if (tty) std::fprintf(stderr, "\n");
    values = e.lux;
    std::uint64_t non_finite = 0;
    for (auto n : e.non_finite) non_finite += n;
    if (non_finite)
      std::cerr << "candela render: warning: " << non_finite
                << " illuminance samples were not finite and were counted as 0 (an estimator fault)\n";
    stopped_early = e.stopped_early;
    if (stopped_early)
      std::cerr << "candela render: illuminance stopped early: " << e.samples_per_pixel << " of " << is.samples
                << " samples per pixel\n";
    text["candela.falseColour.samplesPerPixel"] = std::to_string(e.samples_per_pixel);
    text["candela.falseColour.samplesRequested"] = std::to_string(is.samples);
    text["candela.falseColour.nonFiniteSamples"] = std::to_string(non_finite);
  } else {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) values.push_back(image.xyz(x, y).y);
    text["candela.falseColour.samplesPerPixel"] = std::to_string(samples_per_pixel);
  }
  const FalseColourRange range = plan.range ? FalseColourRange(plan.scale, plan.range->first, plan.range->second, plan.steps)
                                            : FalseColourRange::automatic(plan.scale, values, plan.steps);
  std::vector<FalseColourMark> marks;
  if (plan.overlay_probes) {
    std::vector<ProbeDescription> probes;
    for (const auto& p : d.probes)
      if ((p.kind == ProbeDescription::Kind::luminance) == !lux) probes.push_back(p);
    ProbeRunSettings ps;
    ps.samples = static_cast<std::uint64_t>(plan.overlay_samples);
    ps.seed = settings.seed;
    ps.threads = settings.threads;
    ps.cancel = cancel;
    const ProbeRun run = run_probes(scene, probes, ps);
    stopped_early = stopped_early || run.stopped_early;
    // A point is hidden when a surface lies between it and where the camera ray through its film position starts
    // (any surface: glass hides too). One part in 10^4 of the distance is left out, so that a point on the surface
    // the camera sees is not hidden by that surface.
    const auto hidden = [&](const glm::vec3& p, const glm::vec2& film) {
      const CameraRay cr = camera.generate_ray(film);
      const glm::vec3 to = p - cr.origin;
      const float dist = glm::length(to);
      if (!(dist > 0.0f)) return false;
      Ray ray;
      ray.origin = cr.origin;
      ray.direction = to / dist;
      ray.tmin = cr.tmin;  // what the near clipping plane cuts away hides nothing
      return scene.geometry().occluded(ray, dist * (1.0f - 1e-4f));
    };
    int shown = 0, total = 0, behind = 0;
    for (const auto& r : run.probes)
      for (const auto& pt : r.points) {
        ++total;
        if (pt.photopic.count() == 0) continue;  // stopped before this point had a sample: no value to show
        glm::vec2 film;
        if (!camera.project(pt.position, film)) continue;
        if (film.x < 0.0f || film.y < 0.0f || film.x >= static_cast<float>(w) || film.y >= static_cast<float>(h)) continue;
        if (hidden(pt.position, film)) {
          ++behind;
          continue;
        }
        marks.push_back({film.x, film.y, legend_number(pt.photopic.mean())});
        ++shown;
      }
    std::cerr << "candela render: false colour: " << shown << " of " << total << " probe points in view and not hidden ("
              << behind << " hidden behind surfaces; " << plan.overlay_samples << " samples each"
              << (run.stopped_early ? ", fewer: stopped early" : "") << ")\n";
    text["candela.falseColour.probeSamples"] = std::to_string(plan.overlay_samples);
  }
  const Rgb8Image picture = false_colour_view(values, w, h, range, plan.unit(), marks);
  text["candela.falseColour.quantity"] = lux ? "illuminance" : "luminance";
  text["candela.falseColour.unit"] = lux ? "lx" : "cd/m2";  // PNG text is Latin-1
  text["candela.falseColour.scale"] = plan.scale == FalseColourScale::logarithmic ? "log" : "linear";
  text["candela.falseColour.range"] = legend_number(range.low()) + ":" + legend_number(range.high());
  text["candela.falseColour.steps"] = std::to_string(range.steps());
  // Of the render (whose image a luminance picture shows) or of the picture's own work.
  text["candela.falseColour.stoppedEarly"] = stopped_early || (!lux && render_stopped_early) ? "true" : "false";
  {
    const StopSignals::Writing writing;
    write_png(plan.output, picture, text);
  }
  std::cerr << "candela render: wrote " << plan.output << " (false colour, " << text["candela.falseColour.quantity"]
            << " " << text["candela.falseColour.range"] << " " << plan.unit() << ", " << range.steps() << " steps)\n";
}

}  // namespace candela
