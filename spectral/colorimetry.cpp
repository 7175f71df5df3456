#include "spectral/colorimetry.h"

#include "spectral/cie_observer.h"
#include "spectral/spectral_integration.h"

namespace candela {

Xyz spectrum_to_xyz(const Spectrum& s) {
  return {integrate_product(s, cie_x_bar(), kCieMinNm, kCieMaxNm),
          integrate_product(s, cie_y_bar(), kCieMinNm, kCieMaxNm),
          integrate_product(s, cie_z_bar(), kCieMinNm, kCieMaxNm)};
}

Xyz reflectance_to_xyz(const Spectrum& reflectance, const Spectrum& illuminant) {
  const double white_y = integrate_product(illuminant, cie_y_bar(), kCieMinNm, kCieMaxNm);
  return spectrum_to_xyz(reflectance * illuminant) / white_y;
}

Chromaticity chromaticity(const Xyz& c) {
  const double sum = c.x + c.y + c.z;
  if (sum == 0.0) return {};
  return {c.x / sum, c.y / sum};
}

Xyz xyz_from_chromaticity(const Chromaticity& c, double y_value) {
  if (c.y == 0.0) return {};
  return {c.x * y_value / c.y, y_value, (1.0 - c.x - c.y) * y_value / c.y};
}

Xyz estimate_xyz(const SampledSpectrum& values, const SampledWavelengths& lambda) {
  const SampledXyzBar bar = sample_xyz_bar(lambda);
  Xyz sum;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) {
    const double p = lambda.pdf(i);
    if (p == 0.0) continue;
    const double w = values[i] / p;
    sum.x += bar.x[i] * w;
    sum.y += bar.y[i] * w;
    sum.z += bar.z[i] * w;
  }
  return sum / SampledSpectrum::kSize;
}

}  // namespace candela
