#pragma once
// The radius sequence of progressive photon mapping in its memoryless form
// (Knaus & Zwicker 2011): r_{i+1}^2 = r_i^2 (i + alpha) / (i + 1) for passes
// i = 1, 2, ..., the same for every estimate point, so that each pass is an
// independent estimate and the mean over passes converges to the right value
// (its bias falls like the mean of r_i^2, about i^-(1 - alpha); its variance like
// i^-alpha: at alpha = 2/3 both errors fall as N^-1/3).
//
// progressive_radius2_scale(p, alpha) = r^2 / r_1^2 at pass index p (0-based):
// prod_{k=1..p} (k + alpha) / (k + 1) = Gamma(p + 1 + alpha) / (Gamma(1 + alpha) Gamma(p + 2)).

#include <cmath>
#include <cstdint>

namespace candela {

inline double progressive_radius2_scale(std::uint64_t pass, double alpha) {
  const double p = static_cast<double>(pass);
  return std::exp(std::lgamma(p + 1.0 + alpha) - std::lgamma(1.0 + alpha) - std::lgamma(p + 2.0));
}

}  // namespace candela
