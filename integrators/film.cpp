#include "integrators/film.h"

#include <cmath>

#include "photometry/photometric_constants.h"
#include "spectral/cie_observer.h"

namespace candela {

int SpectralBins::count() const {
  if (!(step_nm > 0.0) || !(end_nm > start_nm)) return 0;
  return static_cast<int>(std::floor((end_nm - start_nm) / step_nm + 1e-9));
}

Film::Film(int width, int height, const SpectralBins* bins)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height) {
  if (bins && bins->count() > 0) {
    bins_ = *bins;
    spectral_enabled_ = true;
    spectral_.assign(pixels_.size() * static_cast<std::size_t>(bins_.count()), 0.0);
  }
}

void Film::add_sample(int x, int y, const SampledSpectrum& radiance, const SampledWavelengths& lambda) {
  const SampledXyzBar bar = sample_xyz_bar(lambda);
  double xyz[3] = {0, 0, 0};
  Pixel& p = pixels_[index(x, y)];
  const int nb = spectral_enabled_ ? bins_.count() : 0;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) {
    const double pdf = lambda.pdf(i);
    if (pdf == 0.0) continue;
    double w = static_cast<double>(radiance[i]) / (pdf * SampledSpectrum::kSize);
    if (!std::isfinite(w)) w = 0.0;  // never let one bad sample poison a pixel
    xyz[0] += bar.x[i] * w, xyz[1] += bar.y[i] * w, xyz[2] += bar.z[i] * w;
    if (nb > 0) {
      const int b = static_cast<int>(std::floor((lambda[i] - bins_.start_nm) / bins_.step_nm));
      if (b >= 0 && b < nb) spectral_[index(x, y) * nb + b] += w / bins_.step_nm;
    }
  }
  for (int c = 0; c < 3; ++c) p.sum[c] += kKm * xyz[c];
  p.sum_y2 += (kKm * xyz[1]) * (kKm * xyz[1]);
  ++p.n;
}

void Film::xyz(int x, int y, double out[3]) const {
  const Pixel& p = pixels_[index(x, y)];
  for (int c = 0; c < 3; ++c) out[c] = p.n ? p.sum[c] / static_cast<double>(p.n) : 0.0;
}

double Film::y_standard_error(int x, int y) const {
  const Pixel& p = pixels_[index(x, y)];
  if (p.n < 2) return 0.0;
  const double n = static_cast<double>(p.n), mean = p.sum[1] / n;
  const double var = std::max(0.0, (p.sum_y2 / n - mean * mean) * n / (n - 1.0));
  return std::sqrt(var / n);
}

double Film::spectral(int x, int y, int b) const {
  const Pixel& p = pixels_[index(x, y)];
  if (!spectral_enabled_ || !p.n) return 0.0;
  return spectral_[index(x, y) * bins_.count() + b] / static_cast<double>(p.n);
}

}  // namespace candela
