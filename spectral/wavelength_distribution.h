#pragma once
// WavelengthDistribution: the density the wavelengths of a scene's paths are
// drawn from. Three kinds (WavelengthStrategy):
//
//  * uniform: 1 / (kLambdaMax - kLambdaMin);
//  * visible: the fixed sech^2 lobe of visible_wavelength_pdf;
//  * adaptive: a defensive mixture
//        p(lambda) = (1 - a) p_scene(lambda) + a p_visible(lambda),
//    where p_scene is proportional to sum over the emitters of
//    (radiant power) * (emission spectrum normalised to unit integral)
//    * (x-bar + y-bar + z-bar), so that wavelengths go where the scene's light
//    is and where the observer sees it (images and probes both), and the
//    visible share a keeps every wavelength of the range reachable with a
//    density of at least a times the lobe's, whatever the materials do.
//
// The adaptive density is represented exactly: piecewise constant on a
// non-uniform grid of bins (a 1 nm base grid, every breakpoint of the
// emitters' spectra, and bisection wherever the target varies fast within
// a bin, which resolves lines down to 0.01 nm FWHM). Each bin holds the exact
// mass (1 - a) * (the target's quadrature over the bin / its total) + a * (the
// lobe's exact mass over the bin), so the density is that sum over the bin's
// width, and sample() returns precisely the density the wavelength was drawn
// from. Bin edges are float-representable and a drawn wavelength is kept
// below its bin's upper edge, so that pdf() at the float a path carries is
// the density it was drawn from.
//
// Hero wavelength sampling is kept: the companions sit at equal spacing in
// the mixture's primary sample space (u + i / N, wrapped), each obtained by
// inverting the mixture's cdf, so each is on its own distributed with p and
// the estimator (1/N) sum f / p stays unbiased; terminate_secondary() works
// unchanged.
//
// A value type: cheap to copy (the table is shared and immutable), safe to
// use from many threads.

#include <memory>
#include <string>
#include <vector>

#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

// The share of the visible lobe in the adaptive mixture. Measured (relative
// variance per sample of F11's Y, hero estimator, quadrature over u): 0.0086
// at a = 0.1, 0.018 at 0.2, 0.034 at 0.3, 0.064 at 0.5, against 1.25 with the
// lobe alone; its X and Z are best near 0.2-0.3 (0.029 / 0.035 at 0.2). The
// density is never below a times the lobe's, so wherever the materials select
// wavelengths the lights barely emit (a green filter under a sodium lamp) the
// variance is at most 1 / a = 5 times the lobe's. 0.2 balances the two.
inline constexpr double kDefaultVisibleShare = 0.2;

// "adaptive", "visible", "uniform"; anything else throws std::invalid_argument
// naming `where` (an option or key path) and the names accepted.
WavelengthStrategy parse_wavelength_strategy(const std::string& text, const std::string& where);
std::string to_string(WavelengthStrategy strategy);

// One light as the adaptive distribution sees it.
struct WavelengthEmitter {
  Spectrum spectrum;          // the shape of its emission (any scale)
  double radiant_power = 0;   // W over the transported range: its weight
  std::string name;           // for describe()
};

class WavelengthDistribution {
 public:
  WavelengthDistribution();  // visible
  static WavelengthDistribution uniform();
  static WavelengthDistribution visible();
  // The adaptive mixture for these emitters; visible_share in (0, 1]. Emitters
  // with no finite positive power, or whose spectrum has no finite positive
  // integral over the range, are left out (their share is 0). With none left,
  // the distribution is the visible lobe itself (strategy() says visible,
  // requested() adaptive). Throws std::invalid_argument for a share outside (0, 1].
  static WavelengthDistribution adapted(const std::vector<WavelengthEmitter>& emitters,
                                        double visible_share = kDefaultVisibleShare);

  // The hero wavelength and its companions from one uniform number u in [0, 1).
  SampledWavelengths sample(double u) const;
  // The density (per nm) at nm; 0 outside [kLambdaMin, kLambdaMax].
  double pdf(double nm) const;
  // The cumulative distribution at nm (0 below the range, 1 above).
  double cdf(double nm) const;
  // Its inverse: u in [0, 1] -> nm, monotone non-decreasing in u.
  double inverse_cdf(double u) const;

  // What is used: adaptive, visible or uniform. adapted() keeps the lobe when
  // it estimates the luminance of the lights' summed emission with no more
  // variance per sample than the mixture (computed when built, by quadrature
  // over u of the hero estimator): broadband light such as D65 or A.
  WavelengthStrategy strategy() const { return strategy_; }
  // What was asked for (adaptive falls back to visible without usable emitters).
  WavelengthStrategy requested() const { return requested_; }
  // adaptive: a; visible: 1; uniform: 0.
  double visible_share() const;
  // adaptive: the piecewise-constant bins (edges.size() == bins + 1); empty otherwise.
  std::size_t bins() const;
  const std::vector<double>& edges() const;
  // adaptive: each emitter's share of p_scene, in the order given to adapted() (0 for those left out).
  const std::vector<double>& emitter_shares() const;
  // One line for `candela info` and logs.
  std::string describe() const;

 private:
  struct Table;
  bool in_use() const { return strategy_ == WavelengthStrategy::adaptive; }
  WavelengthStrategy strategy_ = WavelengthStrategy::visible;
  WavelengthStrategy requested_ = WavelengthStrategy::visible;
  std::shared_ptr<const Table> table_;
};

}  // namespace candela
