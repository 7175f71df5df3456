#pragma once
// A goniometric point light: a point source whose luminous intensity
// I(C, gamma) (cd) comes from a measured candela table (an IES LM-63 or
// EULUMDAT file; candela_table.h), bilinearly interpolated, with one spectral
// shape for every direction. The emitted spectral intensity is
//
//   I_e(lambda, w) = s(lambda) I(C(w), gamma(w))     W sr^-1 nm^-1,
//
// s = scale_to_photometric(shape, 1): K_m int V s d lambda = 1 cd per unit, so
// the table's candela values are the light's true luminous intensity.
//
// Orientation. In the luminaire's frame, gamma = 0 (nadir) is straight down
// and C = 0 the luminaire's length axis; LM-63 type C and CIE C-planes count
// C counter-clockwise seen from above, so the right-handed luminaire frame is
// X = C0 (length), Y = C90 (width), Z = up (gamma 180). With rotation =
// identity the light hangs in the scene (y up) as
//
//   nadir (gamma 0)   -> -y        C = 0   (gamma 90) -> +x
//   zenith (gamma 180) -> +y       C = 90  (gamma 90) -> -z
//                                  C = 180 (gamma 90) -> -x,  C = 270 -> +z
//
// i.e. Z_lum -> +y and X_lum -> +x force Y_lum = +y x +x = -z: a proper
// rotation, so C still runs counter-clockwise seen from above (from +y,
// +x turns to -z). A unit vector w = (x, y, z) in that frame has
//   cos gamma = -y,   C = atan2(-z, x)  (in [0, 360)).
// rotation (proper orthonormal 3x3, column-major glm) then maps that frame
// into the world: world direction = rotation * frame direction.
//
// Scene format (the lead wires it; keys this class expects):
//   {"type": "goniometric", "file": "lum.ies" | "lum.ldt" (by extension),
//    "position": [x, y, z],
//    "rotate": [rx, ry, rz]   degrees, XYZ Euler as scenes/transform.h
//                             (R = Rz Ry Rx), default [0, 0, 0] (nadir -y, C0 +x),
//    "flux": lm               optional: rescale the table to this luminaire flux,
//    "tilt_deg": degrees      optional, default 0: the luminaire's tilt from its
//                             measured position, for an IES file with tilt data
//                             (TILT=INCLUDE or a tilt file): the table is
//                             multiplied by the tilt factor at this angle
//                             (ies_tilt.h); ignored for TILT=NONE and EULUMDAT,
//    "spectrum": <spectrum>   the shape only (e.g. "A" or a blackbody), scaled here}
//
// Flux. luminous_flux() is the exact integral of the interpolated table over
// the sphere (times the optional rescale); describe() reports it next to the
// file's lamp lumens. radiant_power is that times int s d lambda over the
// transported range.
//
// Sampling. sample_li is a delta sample: radiance s I(w) / d^2 along the
// direction from the light to the point. sample_le draws emission directions
// in proportion to the table: a cell (C_i..C_i+1, gamma_j..gamma_j+1) of the
// grid with probability (its exact flux) / (total), then uniformly by solid
// angle within it (C uniform, cos gamma uniform), so the direction pdf is
// P(cell) / solid angle(cell), exact (pdf_le_direction); the photon's weight
// I(w) / pdf then varies only with the interpolant's slope within a cell
// (constant for an isotropic table).

#include <glm/mat3x3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lights/candela_table.h"
#include "lights/eulumdat_file.h"
#include "lights/ies_file.h"
#include "lights/light.h"
#include "spectral/spectrum.h"

namespace candela {

// The unit direction in the default orientation (rotation = identity) of the
// angles (degrees); and back (C in [0, 360), gamma in [0, 180]).
glm::dvec3 c_gamma_direction(double c_deg, double gamma_deg);
struct CGamma {
  double c_deg = 0.0;
  double gamma_deg = 0.0;
};
CGamma direction_c_gamma(const glm::dvec3& unit_direction);

struct GoniometricOptions {
  std::optional<double> flux_lm;      // rescale the table so its flux is this (lm, > 0)
  std::optional<double> lamp_lumens;  // as the file states (describe() only)
  std::string source;                 // file name (describe() only)
  std::optional<double> tilt_factor;  // IES tilt multiplier applied (describe() only)
};

class GoniometricLight final : public Light {
 public:
  // rotation must be orthonormal with determinant +1 (to 1e-4); shape must
  // have luminous content; the table must have positive flux if a flux is
  // requested. Throws std::invalid_argument otherwise.
  GoniometricLight(glm::vec3 position, const glm::mat3& rotation, CandelaTable table, const Spectrum& shape,
                   GoniometricOptions options = {});
  static GoniometricLight from_ies(const IesFile& file, glm::vec3 position, const glm::mat3& rotation,
                                   const Spectrum& shape, std::optional<double> flux_lm = std::nullopt,
                                   double tilt_deg = 0.0);
  static GoniometricLight from_eulumdat(const EulumdatFile& file, glm::vec3 position, const glm::mat3& rotation,
                                        const Spectrum& shape, std::optional<double> flux_lm = std::nullopt);

  std::optional<LightLiSample> sample_li(const LightSampleContext& ctx, const glm::vec2& u,
                                         const SampledWavelengths& lambda) const override;
  std::optional<LightLeSample> sample_le(const glm::vec2& u_position, const glm::vec2& u_direction,
                                         const SampledWavelengths& lambda) const override;
  double radiant_power() const override;
  std::optional<LightBounds> bounds() const override;  // the table's peak intensity
  Spectrum emission_spectrum() const override { return shape_; }
  LuminousFlux luminous_flux() const override;
  bool is_delta() const override { return true; }
  std::string describe() const override;

  // Luminous intensity (cd, after any rescale) toward unit world direction w (leaving the light).
  double intensity(const glm::vec3& w) const;
  // The solid-angle density sample_le has for unit world direction w.
  float pdf_le_direction(const glm::vec3& w) const;

  const glm::vec3& position() const { return position_; }
  const CandelaTable& table() const { return table_; }  // after any rescale
  double rescale() const { return rescale_; }           // 1 unless flux was requested
  const std::string& source() const { return options_.source; }  // the file read, if any
  const Spectrum& spectral_shape() const { return shape_; }  // s: 1 cd per unit

 private:
  glm::vec3 position_;
  glm::dmat3 rotation_, to_local_;
  CandelaTable table_;
  Spectrum shape_;
  GoniometricOptions options_;
  double rescale_ = 1.0;
  double shape_integral_ = 0.0;  // int s d lambda over the transported range
  // Emission sampling over the grid cells (i, j), index i * (ng - 1) + j.
  std::vector<double> cdf_;         // size cells + 1, cdf_.back() == 1
  std::vector<double> cos_gamma_;   // per gamma angle
  double total_flux_ = 0.0;
};

}  // namespace candela
