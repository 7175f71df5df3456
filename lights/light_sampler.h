#pragma once
// Chooses one light for next-event estimation: with probability proportional
// to its radiant power over the transported range (default), uniformly, or by
// where the shading point is (spatial). Built once per scene.
//
// Spatial: a light at a finite distance weighs peak_intensity cos / max(d^2,
// r^2) (its LightBounds; d from the point to the bounds' centre, r their
// radius; cos the largest |cosine| between the point's normal and a direction
// into the bounds, either side, since a BSDF may transmit), the most
// irradiance it can give the point; a light at infinity weighs its
// irradiance_bound(). Every light keeps a share of its power-proportional
// probability (kSpatialPowerShare, 0.1 %), so that a light of positive power
// is never left out and the estimator stays unbiased whatever the bounds say.
// The share is small because it skews the estimate: with an exact importance,
// a sample is the sum over the lights divided by the 1 - share the spatial
// choice has, except the rare samples of the power share.
// O(number of lights) per choice and per probability (no light tree): meant
// for scenes of up to a few hundred lights.

#include <memory>
#include <optional>
#include <vector>

#include "lights/light.h"

namespace candela {

enum class LightSelection { power, uniform, spatial };

class LightSampler {
 public:
  // The defensive share of the spatial choice: the power-proportional probability's weight.
  static constexpr double kSpatialPowerShare = 1e-3;

  LightSampler() = default;
  LightSampler(const std::vector<const Light*>& lights, LightSelection selection);

  struct Choice {
    const Light* light = nullptr;
    std::size_t index = 0;
    float probability = 0.0f;
  };
  // u in [0, 1); an empty sampler returns a choice with light == nullptr. The context-free forms are the power or
  // uniform choice (spatial: the power-proportional one, for reports).
  Choice sample(float u) const;
  float probability(std::size_t index) const;
  // The choice for a shading point: the context-free one unless the selection is spatial.
  Choice sample(const LightSampleContext& ctx, float u) const;
  float probability(const LightSampleContext& ctx, std::size_t index) const;

  std::size_t size() const { return lights_.size(); }
  // True when the choice depends on the shading point (spatial, more than one light).
  bool spatial() const { return selection_ == LightSelection::spatial && lights_.size() > 1; }

 private:
  double spatial_weight(const LightSampleContext& ctx, std::size_t index) const;
  double spatial_total(const LightSampleContext& ctx) const;
  // (1 - kSpatialPowerShare) weight / total + kSpatialPowerShare P_power(i); P_power(i) when total is 0.
  float mixed_probability(double weight, double total, std::size_t i) const;

  std::vector<const Light*> lights_;
  LightSelection selection_ = LightSelection::power;
  std::vector<double> cdf_;  // cdf_[i] = P(index <= i), context-free
  std::vector<std::optional<LightBounds>> bounds_;  // spatial
  std::vector<double> irradiance_bound_;            // spatial: lights without bounds
};

}  // namespace candela
