#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "integrators/renderer.h"
#include "integrators/snell_trace_2d.h"
#include "materials/index_of_refraction.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// The shipped spectroscope scene (scenes/prism.json) renders the slit where
// Snell's law puts it, wavelength by wavelength. The slit's white emission is
// replaced by a narrow line (450, 550 or 650 nm) and everything but the prism
// and the slit is removed; the luminance-weighted centroid column of the
// rendered slit image is compared with the column an independent 2-D trace
// (Snell's law at both faces of the prism's cross-section, Sellmeier BK7)
// predicts for that wavelength.

using test::cross;
using test::Ray2;
using test::through_prism;
using test::Vec2;

struct PrismScene {
  nlohmann::json json;
  Vec2 prism[3];
  Vec2 slit_centre;
};

PrismScene load_prism_scene() {
  const std::string path = std::string(CANDELA_SOURCE_DIR) + "/scenes/prism.json";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  PrismScene s;
  s.json = nlohmann::json::parse(in);
  nlohmann::json shapes = nlohmann::json::array();
  for (const auto& shape : s.json["shapes"]) {
    if (shape.value("material", "") == "bk7") {
      const auto& p = shape["positions"];  // vertices 0..2: the cross-section at the base
      for (int i = 0; i < 3; ++i) s.prism[i] = {p[3 * i].get<double>(), p[3 * i + 2].get<double>()};
      shapes.push_back(shape);
    } else if (shape.contains("emission")) {
      const auto& c = shape["corner"];
      const auto& e = shape["edge1"];
      s.slit_centre = {c[0].get<double>() + 0.5 * e[0].get<double>(), c[2].get<double>() + 0.5 * e[2].get<double>()};
      shapes.push_back(shape);
    }
  }
  s.json["shapes"] = shapes;
  s.json["lights"] = nlohmann::json::array();
  return s;
}

struct SlitImage {
  double predicted = 0.0;  // film x (pixels) of the predicted slit centre
  double centroid = 0.0;   // luminance-weighted mean film x of the render
  double sigma = 0.0;      // its standard error
};

SlitImage render_slit(double line_nm) {
  PrismScene s = load_prism_scene();
  for (auto& shape : s.json["shapes"])
    if (shape.contains("emission")) shape["emission"]["spectrum"] = {{"line", line_nm}, {"fwhm", 4}};
  const SceneDescription d = parse_scene(s.json.dump(), "prism.json");
  const auto scene = Scene::build(d);

  // The shipped camera's horizontal scale, cut to a strip of rows around the
  // centre line (the vertical field of view shrinks with the row count).
  const int width = d.camera->width, full_height = d.camera->height, height = 6;
  const double tan_half = std::tan(d.camera->fov_deg * M_PI / 360.0) * height / full_height;
  const float fov = static_cast<float>(2.0 * std::atan(tan_half) * 180.0 / M_PI);
  const Camera camera(d.camera->position, d.camera->look_at, d.camera->up, fov, width, height);

  // Prediction: bisection on the film x at which the refracted centre-line
  // ray passes through the slit's centre line (the camera looks horizontally
  // along the prism's cross-section plane).
  const double n = named_glass("BK7").value()(line_nm);
  const auto miss = [&](double fx) -> std::optional<double> {
    const CameraRay cr = camera.generate_ray({static_cast<float>(fx), 0.5f * static_cast<float>(height)});
    const auto out = through_prism(s.prism, {{cr.origin.x, cr.origin.z}, {cr.direction.x, cr.direction.z}}, n);
    if (!out) return std::nullopt;
    return cross(out->d, s.slit_centre - out->o);
  };
  // Bracket: the first sign change between neighbouring columns whose rays
  // cross the prism.
  double lo = -1.0, hi = -1.0;
  std::optional<double> previous;
  for (int x = 0; x <= width && hi < 0.0; ++x) {
    const auto m = miss(x);
    if (m && previous && *m * *previous <= 0.0) lo = x - 1, hi = x;
    previous = m;
  }
  EXPECT_GE(lo, 0.0) << "the slit is not seen through the prism at " << line_nm << " nm";
  for (int i = 0; i < 60 && lo >= 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    const auto m_lo = miss(lo), m_mid = miss(mid);
    (m_lo && m_mid && *m_lo * *m_mid <= 0.0 ? hi : lo) = mid;
  }
  SlitImage r;
  r.predicted = 0.5 * (lo + hi);

  Film film(width, height);
  RenderSettingsResolved settings;
  settings.spp = 256;
  settings.tracer.max_depth = 8;
  settings.seed = 11;
  render_image(*scene, camera, settings, film, {});

  // Centroid over a window of +-30 pixels around the prediction (the slit's
  // image is about 5 pixels wide; the spectrum spreads over about 60).
  double sw = 0.0, swx = 0.0;
  const int c0 = std::max(0, static_cast<int>(r.predicted) - 30), c1 = std::min(width, static_cast<int>(r.predicted) + 31);
  for (int x = c0; x < c1; ++x)
    for (int y = 0; y < height; ++y) {
      double xyz[3];
      film.xyz(x, y, xyz);
      sw += xyz[1];
      swx += xyz[1] * (x + 0.5);
    }
  EXPECT_GT(sw, 0.0) << line_nm << " nm: no light in the window";
  r.centroid = swx / sw;
  double var = 0.0;
  for (int x = c0; x < c1; ++x)
    for (int y = 0; y < height; ++y) {
      const double se = film.y_standard_error(x, y);
      var += std::pow((x + 0.5 - r.centroid) / sw * se, 2);
    }
  r.sigma = std::sqrt(var);
  return r;
}

TEST(PrismDispersion, SlitImagesLieWhereSnellsLawPutsThem) {
  double previous = 1e30;
  for (const double nm : {450.0, 550.0, 650.0}) {
    const SlitImage r = render_slit(nm);
    std::printf("%g nm: predicted film x %.3f, rendered centroid %.3f +- %.3f px\n", nm, r.predicted, r.centroid,
                r.sigma);
    // 4 standard errors plus a quarter pixel for the box-filtered pixels.
    EXPECT_LT(std::abs(r.centroid - r.predicted), 4.0 * r.sigma + 0.25) << nm << " nm";
    // Shorter wavelengths are deviated more: further right (larger x) in this view.
    EXPECT_LT(r.predicted, previous);
    previous = r.predicted;
  }
}

}  // namespace
}  // namespace candela
