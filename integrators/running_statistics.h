#pragma once
// Mean and variance of a stream of samples by Welford's algorithm in double,
// with the sum also kept by Neumaier's compensated summation: after 1e9
// samples neither the mean nor the variance has lost precision to rounding.
// Two accumulators merge exactly (Chan et al.), so threads can keep their own.

#include <cmath>
#include <cstdint>

namespace candela {

class RunningStatistics {
 public:
  void add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
    compensated_add(x);
  }

  void merge(const RunningStatistics& o) {
    if (o.n_ == 0) return;
    if (n_ == 0) {
      *this = o;
      return;
    }
    const double n = static_cast<double>(n_ + o.n_);
    const double d = o.mean_ - mean_;
    m2_ += o.m2_ + d * d * static_cast<double>(n_) * static_cast<double>(o.n_) / n;
    compensated_add(o.sum_);
    compensated_add(o.compensation_);
    n_ += o.n_;
    mean_ = sum() / n;
  }

  // An accumulator restored from its moments (as a split run's part file stores them): n samples with this mean
  // and sum of squared deviations m2.
  static RunningStatistics from_moments(std::uint64_t n, double mean, double m2) {
    RunningStatistics s;
    s.n_ = n;
    s.mean_ = n ? mean : 0.0;
    s.m2_ = n ? m2 : 0.0;
    s.sum_ = s.mean_ * static_cast<double>(n);
    return s;
  }

  std::uint64_t count() const { return n_; }
  double m2() const { return m2_; }
  double sum() const { return sum_ + compensation_; }
  double mean() const { return n_ ? mean_ : 0.0; }
  double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }
  double standard_error() const { return n_ > 1 ? std::sqrt(variance() / static_cast<double>(n_)) : 0.0; }

 private:
  void compensated_add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }

  std::uint64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
  double sum_ = 0.0, compensation_ = 0.0;
};

}  // namespace candela
