#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "integrators/renderer.h"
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

struct Vec2 {
  double x, z;
};
Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.z + b.z}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }
Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.z}; }
double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.z * b.z; }
double cross(Vec2 a, Vec2 b) { return a.x * b.z - a.z * b.x; }

// Refraction of unit d at a surface with unit normal nrm facing against d,
// eta = n_incident / n_transmitted; nullopt on total internal reflection.
std::optional<Vec2> refract(Vec2 d, Vec2 nrm, double eta) {
  const double c = -dot(d, nrm);
  const double k = 1.0 - eta * eta * (1.0 - c * c);
  if (k < 0.0) return std::nullopt;
  return eta * d + (eta * c - std::sqrt(k)) * nrm;
}

struct Ray2 {
  Vec2 o, d;
};

// The ray o + t d through the triangle tri (x, z), refracted in and out with
// index n; nullopt when it misses the triangle or is totally reflected.
std::optional<Ray2> through_prism(const Vec2 tri[3], Ray2 r, double n) {
  int skip = -1;
  for (int pass = 0; pass < 2; ++pass) {
    double best_t = 1e30;
    int best = -1;
    for (int k = 0; k < 3; ++k) {
      if (k == skip) continue;
      const Vec2 a = tri[k], e = tri[(k + 1) % 3] - tri[k];
      const double den = cross(r.d, e);
      if (std::abs(den) < 1e-15) continue;
      const double t = cross(a - r.o, e) / den;
      const double u = cross(a - r.o, r.d) / den;
      if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best_t) best_t = t, best = k;
    }
    if (best < 0) return std::nullopt;
    const Vec2 e = tri[(best + 1) % 3] - tri[best];
    Vec2 nrm{e.z / std::hypot(e.x, e.z), -e.x / std::hypot(e.x, e.z)};
    if (dot(nrm, r.d) > 0.0) nrm = -1.0 * nrm;
    r.o = r.o + best_t * r.d;
    const auto refracted = refract(r.d, nrm, pass == 0 ? 1.0 / n : n);
    if (!refracted) return std::nullopt;
    r.d = *refracted;
    skip = best;
  }
  return r;
}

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
  const PerspectiveCamera camera(d.camera->position, d.camera->look_at, d.camera->up, fov, width, height);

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
