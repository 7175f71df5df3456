#pragma once
// Chooses one light for next-event estimation: with probability proportional
// to its radiant power over the transported range (default), or uniformly.
// Built once per scene; O(log n) sampling from a cumulative table.

#include <memory>
#include <vector>

#include "lights/light.h"

namespace candela {

enum class LightSelection { power, uniform };

class LightSampler {
 public:
  LightSampler() = default;
  LightSampler(const std::vector<const Light*>& lights, LightSelection selection);

  struct Choice {
    const Light* light = nullptr;
    std::size_t index = 0;
    float probability = 0.0f;
  };
  // u in [0, 1); an empty sampler returns a choice with light == nullptr.
  Choice sample(float u) const;
  float probability(std::size_t index) const;
  std::size_t size() const { return lights_.size(); }

 private:
  std::vector<const Light*> lights_;
  std::vector<double> cdf_;  // cdf_[i] = P(index <= i)
};

}  // namespace candela
