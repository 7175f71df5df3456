#pragma once
// The bias of a progressive photon-mapping estimate, estimated from its own
// passes. Pass i gives an independent estimate x_i with radius r_i; for a
// smooth density its expectation is E + b t_i to second order in the radius
// (t_i = r_i^2 / r_1^2; the kernel's bias is grad^2 E <rho^2> / 4, proportional
// to r^2) and its variance sigma^2 / t_i (a disk of area pi r^2 holds t_i
// times the photons of the first). A weighted least-squares fit of x_i = a + b t_i
// (weights t_i) estimates b and its standard error from the residuals; the
// mean of the passes then has the bias b mean(t), reported with the standard
// error mean(t) se(b). This is an extrapolation along the radius sequence
// (a Richardson-style estimate, in the spirit of Hachisuka, Jarosz and Jensen
// 2010's error estimation), exact for a density whose curvature is constant
// over the largest disk; where the radius spans a feature (a caustic's edge)
// the second-order model is wrong and the estimate is only indicative.
//
// The sums merge exactly (a split run adds its parts).

#include <array>
#include <cmath>
#include <cstdint>

namespace candela {

class ProgressiveBiasFit {
 public:
  void add(double x, double t) {
    ++n_;
    sum_t_ += t;
    s_ += t, st_ += t * t, stt_ += t * t * t, sx_ += t * x, stx_ += t * t * x, sxx_ += t * x * x;
  }
  void merge(const ProgressiveBiasFit& o) {
    n_ += o.n_, sum_t_ += o.sum_t_;
    s_ += o.s_, st_ += o.st_, stt_ += o.stt_, sx_ += o.sx_, stx_ += o.stx_, sxx_ += o.sxx_;
  }
  // The running sums (sum t, then the weighted sums below), to store a split run's part and restore it.
  std::array<double, 7> sums() const { return {sum_t_, s_, st_, stt_, sx_, stx_, sxx_}; }
  static ProgressiveBiasFit from_sums(std::uint64_t n, const std::array<double, 7>& v) {
    ProgressiveBiasFit f;
    f.n_ = n;
    f.sum_t_ = v[0], f.s_ = v[1], f.st_ = v[2], f.stt_ = v[3], f.sx_ = v[4], f.stx_ = v[5], f.sxx_ = v[6];
    return f;
  }
  std::uint64_t count() const { return n_; }
  // Needs 3 passes or more with different radii.
  bool valid() const { return n_ >= 3 && delta() > 1e-12 * s_ * stt_; }
  // The bias of the unweighted mean of the passes, and its standard error.
  double bias() const { return valid() ? slope() * mean_t() : 0.0; }
  double bias_standard_error() const {
    if (!valid()) return 0.0;
    const double a = intercept(), b = slope();
    const double rss = std::max(0.0, sxx_ - a * sx_ - b * stx_);
    const double sigma2 = rss / static_cast<double>(n_ - 2);
    return mean_t() * std::sqrt(sigma2 * s_ / delta());
  }
  double mean_t() const { return n_ ? sum_t_ / static_cast<double>(n_) : 0.0; }

 private:
  double delta() const { return s_ * stt_ - st_ * st_; }
  double slope() const { return (s_ * stx_ - st_ * sx_) / delta(); }
  double intercept() const { return (stt_ * sx_ - st_ * stx_) / delta(); }

  std::uint64_t n_ = 0;
  double sum_t_ = 0.0;
  // Weighted sums (weight w = t): sum w, w t, w t^2, w x, w t x, w x^2.
  double s_ = 0.0, st_ = 0.0, stt_ = 0.0, sx_ = 0.0, stx_ = 0.0, sxx_ = 0.0;
};

}  // namespace candela
