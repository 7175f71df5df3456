#include "photometry/photometry.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "photometry/photometric_constants.h"
#include "spectral/blackbody.h"
#include "spectral/cie_observer.h"
#include "spectral/dense_spectrum.h"
#include "spectral/spectral_integration.h"

namespace candela {

double max_luminous_efficacy(Vision vision) { return vision == Vision::photopic ? kKm : kKmScotopic; }

const Spectrum& luminous_efficiency(Vision vision) {
  return vision == Vision::photopic ? photopic_v() : scotopic_v();
}

double photometric_integral(const Spectrum& s, Vision vision) {
  return max_luminous_efficacy(vision) * integrate_product(s, luminous_efficiency(vision), kCieMinNm, kCieMaxNm);
}

LuminousFlux luminous_flux(const Spectrum& s, Vision v) { return {photometric_integral(s, v)}; }
LuminousIntensity luminous_intensity(const Spectrum& s, Vision v) { return {photometric_integral(s, v)}; }
Illuminance illuminance(const Spectrum& s, Vision v) { return {photometric_integral(s, v)}; }
LuminousExitance luminous_exitance(const Spectrum& s, Vision v) { return {photometric_integral(s, v)}; }
Luminance luminance(const Spectrum& s, Vision v) { return {photometric_integral(s, v)}; }

LuminousEfficacy luminous_efficacy(const Spectrum& s, double lo_nm, double hi_nm, Vision vision) {
  const double radiant = integrate(s, lo_nm, hi_nm);
  if (!(radiant > 0.0)) return {0.0};
  return {photometric_integral(s, vision) / radiant};
}

LuminousEfficacy blackbody_luminous_efficacy(double kelvin, Vision vision) {
  return {photometric_integral(blackbody_spectrum(kelvin), vision) / blackbody_total_radiance(kelvin)};
}

double photometric_scale(const Spectrum& shape, double target, Vision vision) {
  if (!std::isfinite(target) || target < 0.0) {
    std::ostringstream s;
    s << "photometric value " << target << " must be finite and >= 0";
    throw std::invalid_argument(s.str());
  }
  if (target == 0.0) return 0.0;
  const double unit_value = photometric_integral(shape, vision);
  if (!(unit_value > 0.0)) {
    throw std::invalid_argument("spectrum '" + shape.describe() +
                                "' has no luminous content, so it cannot be scaled to a photometric value");
  }
  return target / unit_value;
}

Spectrum scale_to_photometric(const Spectrum& shape, double target, Vision vision) {
  return shape * photometric_scale(shape, target, vision);
}

namespace {
// V and V' baked for the per-sample estimates (dense_spectrum.h): an O(1)
// lookup in place of a binary search in the tables, the same values to
// rounding (the tables are linear between their 1 nm nodes, which the baked
// cubics reproduce). Built once, immutable after.
const DenseSpectrum& dense_luminous_efficiency(Vision vision) {
  static const DenseSpectrum photopic(photopic_v()), scotopic(scotopic_v());
  return vision == Vision::photopic ? photopic : scotopic;
}
}  // namespace

double estimate_photometric(const SampledSpectrum& values, const SampledWavelengths& lambda, Vision vision) {
  const SampledSpectrum v = dense_luminous_efficiency(vision).sample(lambda);
  double sum = 0.0;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) {
    const double p = lambda.pdf(i);
    if (p != 0.0) sum += v[i] * static_cast<double>(values[i]) / p;
  }
  return max_luminous_efficacy(vision) * sum / SampledSpectrum::kSize;
}

}  // namespace candela
