#include "lights/light_sampler.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace candela {

LightSampler::LightSampler(const std::vector<const Light*>& lights, LightSelection selection)
    : lights_(lights), selection_(selection) {
  std::vector<double> w(lights.size(), 1.0);
  if (selection != LightSelection::uniform) {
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
  if (selection == LightSelection::spatial)
    for (const Light* l : lights) {
      bounds_.push_back(l->bounds());
      const double e = l->irradiance_bound();
      irradiance_bound_.push_back(std::isfinite(e) && e > 0.0 ? e : 0.0);
    }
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

double LightSampler::spatial_weight(const LightSampleContext& ctx, std::size_t i) const {
  const auto& b = bounds_[i];
  if (!b) return irradiance_bound_[i];
  const glm::dvec3 d = glm::dvec3(b->centre) - glm::dvec3(ctx.p);
  const double r = b->radius, dist2 = glm::dot(d, d);
  double cosine = 1.0;  // the largest |cos| between the normal and a direction into the bounding sphere
  const glm::dvec3 n(ctx.n);
  const double nn = glm::dot(n, n);
  if (nn > 0.0 && dist2 > r * r) {
    const double dist = std::sqrt(dist2);
    const double c = std::min(1.0, std::abs(glm::dot(n, d)) / (std::sqrt(nn) * dist));
    const double sin_cone = r / dist, cos_cone = std::sqrt(std::max(0.0, 1.0 - sin_cone * sin_cone));
    cosine = std::min(1.0, c * cos_cone + std::sqrt(std::max(0.0, 1.0 - c * c)) * sin_cone);
  }
  const double w = b->peak_intensity * cosine / std::max({dist2, r * r, 1e-12});
  return std::isfinite(w) && w > 0.0 ? w : 0.0;
}

double LightSampler::spatial_total(const LightSampleContext& ctx) const {
  double total = 0.0;
  for (std::size_t i = 0; i < lights_.size(); ++i) total += spatial_weight(ctx, i);
  return total;
}

float LightSampler::mixed_probability(double weight, double total, std::size_t i) const {
  const double power = probability(i);
  if (!(total > 0.0)) return static_cast<float>(power);
  return static_cast<float>((1.0 - kSpatialPowerShare) * weight / total + kSpatialPowerShare * power);
}

float LightSampler::probability(const LightSampleContext& ctx, std::size_t i) const {
  if (!spatial()) return probability(i);
  if (i >= lights_.size()) return 0.0f;
  return mixed_probability(spatial_weight(ctx, i), spatial_total(ctx), i);
}

LightSampler::Choice LightSampler::sample(const LightSampleContext& ctx, float u) const {
  if (!spatial()) return sample(u);
  // The weights, kept for the scan below when there are few enough lights (else computed again).
  constexpr std::size_t kKept = 64;
  double kept[kKept];
  const bool keep = lights_.size() <= kKept;
  double total = 0.0;
  for (std::size_t k = 0; k < lights_.size(); ++k) {
    const double w = spatial_weight(ctx, k);
    if (keep) kept[k] = w;
    total += w;
  }
  const auto weight_of = [&](std::size_t k) { return keep ? kept[k] : spatial_weight(ctx, k); };
  std::size_t i = 0;
  double weight = 0.0;
  if (!(total > 0.0) || u < kSpatialPowerShare) {
    // The power-proportional share (or all of it when no light has a spatial weight here).
    const float v = total > 0.0 ? static_cast<float>(u / kSpatialPowerShare) : u;
    i = sample(std::min(v, 0x1.fffffep-1f)).index;
    weight = total > 0.0 ? weight_of(i) : 0.0;
  } else {
    const double target = (u - kSpatialPowerShare) / (1.0 - kSpatialPowerShare) * total;
    double sum = 0.0;
    std::size_t last_positive = 0;
    i = lights_.size();
    for (std::size_t k = 0; k < lights_.size() && i == lights_.size(); ++k) {
      const double w = weight_of(k);
      if (!(w > 0.0)) continue;
      sum += w;
      last_positive = k, weight = w;
      if (target < sum) i = k;
    }
    if (i == lights_.size()) i = last_positive;  // past the last light through rounding
  }
  return {lights_[i], i, mixed_probability(weight, total, i)};
}

}  // namespace candela
