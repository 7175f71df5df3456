#pragma once
// `candela render --false-colour QUANTITY OUT.png`: a false-colour picture
// over the rendered view (imaging/false_colour_view.h) of the luminance of
// every pixel (cd/m², the film's Y) or of the illuminance reaching the surface
// seen through it (lx, integrators/illuminance_image.h, computed only when
// asked for), with iso-lines and a labelled legend, optionally with the
// scene's probes drawn on it and labelled with their measured values.

#include <CLI/CLI.hpp>
#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "imaging/false_colour.h"
#include "imaging/xyz_image.h"
#include "integrators/camera.h"
#include "integrators/renderer.h"
#include "scenes/scene.h"
#include "scenes/scene_description.h"

namespace candela {

// As given on the command line.
struct FalseColourRequest {
  std::vector<std::string> target;  // {QUANTITY, OUT.png}; empty: no false-colour picture
  std::string scale = "linear";
  std::string range;                // "MIN:MAX"; empty: automatic
  int steps = 8;
  bool overlay_probes = false;
  int overlay_samples = 4096;       // per probe point
};

// Checked, before any rendering.
struct FalseColourPlan {
  enum class Quantity { luminance, illuminance } quantity = Quantity::luminance;
  std::string output;
  FalseColourScale scale = FalseColourScale::linear;
  std::optional<std::pair<double, double>> range;
  int steps = 8;
  bool overlay_probes = false;
  int overlay_samples = 4096;
  std::string unit() const { return quantity == Quantity::luminance ? "cd/m²" : "lx"; }
};

void add_false_colour_options(CLI::App& command, FalseColourRequest& request);

// Nothing when no picture was asked for. Throws std::invalid_argument naming the option and what it expects.
std::optional<FalseColourPlan> plan_false_colour(const FalseColourRequest& request);

// Computes what the picture shows, draws it and writes it (the final name appears only when complete). For
// illuminance: samples_per_pixel samples (the render's, as traced) with the render's seed and threads, a progress
// line on stderr when it is a terminal. cancel (the stop signal's flag) set before an illuminance picture means
// none is written; set while one is computed, or while the overlay's probes are, stops that work after its
// current round and writes the picture of what was computed (candela.falseColour.stoppedEarly "true" in the PNG).
// A luminance picture takes nothing beyond the image and is written either way (stoppedEarly "true" when the
// render was: render_stopped_early).
void write_false_colour(const FalseColourPlan& plan, const Scene& scene, const SceneDescription& description,
                        const Camera& camera, const XyzImage& image, const RenderSettingsResolved& settings,
                        int samples_per_pixel, bool render_stopped_early, const std::atomic<bool>* cancel);

}  // namespace candela
