#include "spectral/spectrum.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace candela {

void SpectrumNode::breakpoints(double, double, std::vector<double>&) const {}

namespace {

class ConstantNode final : public SpectrumNode {
 public:
  explicit ConstantNode(double c) : c_(c) {}
  double eval(double) const override { return c_; }
  double max_value() const override { return c_; }
  std::string describe() const override {
    std::ostringstream s;
    s << "constant " << c_;
    return s.str();
  }

 private:
  double c_;
};

class SumNode final : public SpectrumNode {
 public:
  SumNode(Spectrum a, Spectrum b) : a_(std::move(a)), b_(std::move(b)) {}
  double eval(double nm) const override { return a_(nm) + b_(nm); }
  double max_value() const override { return a_.max_value() + b_.max_value(); }
  SpectralDomain domain() const override {
    const auto da = a_.domain(), db = b_.domain();
    return {std::min(da.lo, db.lo), std::max(da.hi, db.hi)};
  }
  void breakpoints(double lo, double hi, std::vector<double>& out) const override {
    for (double x : a_.breakpoints(lo, hi)) out.push_back(x);
    for (double x : b_.breakpoints(lo, hi)) out.push_back(x);
  }
  std::string describe() const override { return "(" + a_.describe() + ") + (" + b_.describe() + ")"; }

 private:
  Spectrum a_, b_;
};

class ProductNode final : public SpectrumNode {
 public:
  ProductNode(Spectrum a, Spectrum b) : a_(std::move(a)), b_(std::move(b)) {}
  double eval(double nm) const override { return a_(nm) * b_(nm); }
  double max_value() const override { return a_.max_value() * b_.max_value(); }
  SpectralDomain domain() const override {
    const auto da = a_.domain(), db = b_.domain();
    return {std::max(da.lo, db.lo), std::min(da.hi, db.hi)};
  }
  void breakpoints(double lo, double hi, std::vector<double>& out) const override {
    for (double x : a_.breakpoints(lo, hi)) out.push_back(x);
    for (double x : b_.breakpoints(lo, hi)) out.push_back(x);
  }
  std::string describe() const override { return "(" + a_.describe() + ") * (" + b_.describe() + ")"; }

 private:
  Spectrum a_, b_;
};

class ScaledNode final : public SpectrumNode {
 public:
  ScaledNode(Spectrum a, double s) : a_(std::move(a)), s_(s) {}
  double eval(double nm) const override { return s_ * a_(nm); }
  double max_value() const override { return s_ * a_.max_value(); }
  SpectralDomain domain() const override { return a_.domain(); }
  void breakpoints(double lo, double hi, std::vector<double>& out) const override {
    for (double x : a_.breakpoints(lo, hi)) out.push_back(x);
  }
  std::string describe() const override {
    std::ostringstream s;
    s << s_ << " * (" << a_.describe() << ")";
    return s.str();
  }

 private:
  Spectrum a_;
  double s_;
};

}  // namespace

Spectrum::Spectrum() : node_(std::make_shared<ConstantNode>(0.0)) {}
Spectrum::Spectrum(std::shared_ptr<const SpectrumNode> node) : node_(std::move(node)) {}

SampledSpectrum Spectrum::sample(const SampledWavelengths& lambda) const {
  SampledSpectrum s;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) s[i] = static_cast<float>(node_->eval(lambda[i]));
  return s;
}

std::vector<double> Spectrum::breakpoints(double lo, double hi) const {
  std::vector<double> out;
  node_->breakpoints(lo, hi, out);
  return out;
}

Spectrum operator+(const Spectrum& a, const Spectrum& b) { return Spectrum(std::make_shared<SumNode>(a, b)); }
Spectrum operator*(const Spectrum& a, const Spectrum& b) { return Spectrum(std::make_shared<ProductNode>(a, b)); }
Spectrum operator*(const Spectrum& a, double s) { return Spectrum(std::make_shared<ScaledNode>(a, s)); }

Spectrum constant_spectrum(double value) { return Spectrum(std::make_shared<ConstantNode>(value)); }

}  // namespace candela
