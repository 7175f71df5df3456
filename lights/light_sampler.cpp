#include "lights/light_sampler.h"

#include <algorithm>
#include <cmath>

namespace candela {

LightSampler::LightSampler(const std::vector<const Light*>& lights, LightSelection selection) : lights_(lights) {
  std::vector<double> w(lights.size(), 1.0);
  if (selection == LightSelection::power) {
    double total = 0.0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const double p = lights[i]->radiant_power();
      w[i] = std::isfinite(p) && p > 0.0 ? p : 0.0;
      total += w[i];
    }
    if (!(total > 0.0)) std::fill(w.begin(), w.end(), 1.0);  // all dark: fall back to uniform
  }
  double sum = 0.0;
  for (double x : w) cdf_.push_back(sum += x);
  for (double& c : cdf_) c /= sum;
  if (!cdf_.empty()) cdf_.back() = 1.0;
}

LightSampler::Choice LightSampler::sample(float u) const {
  if (lights_.empty()) return {};
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), static_cast<double>(u));
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - cdf_.begin()), lights_.size() - 1);
  return {lights_[i], i, probability(i)};
}

float LightSampler::probability(std::size_t i) const {
  if (i >= cdf_.size()) return 0.0f;
  return static_cast<float>(cdf_[i] - (i ? cdf_[i - 1] : 0.0));
}

}  // namespace candela
