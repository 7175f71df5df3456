#include "spectral/blackbody.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "spectral/physical_constants.h"

namespace candela {

double planck_radiance(double lambda_nm, double kelvin) {
  if (!(lambda_nm > 0.0) || !(kelvin > 0.0)) return 0.0;
  const double lambda = lambda_nm * 1e-9;  // m
  const double x = kSecondRadiationConstant / (lambda * kelvin);
  // 2 h c^2 / lambda^5, per metre of wavelength; computed as a product of
  // moderate factors so that lambda^5 cannot underflow over 1 nm..1 m.
  const double inv_l = 1.0 / lambda;
  const double prefactor = 2.0 * kPlanck * kSpeedOfLight * kSpeedOfLight * inv_l * inv_l * inv_l * inv_l * inv_l;
  double planck_factor;  // 1 / (e^x - 1)
  if (x > 700.0) {
    planck_factor = std::exp(-x);  // e^x - 1 = e^x to double precision; e^-x may underflow to 0, correctly
  } else {
    planck_factor = 1.0 / std::expm1(x);
  }
  return prefactor * planck_factor * 1e-9;  // per nm
}

double wien_peak_nm(double kelvin) { return kWienDisplacement / kelvin * 1e9; }

double blackbody_total_radiance(double kelvin) {
  return kStefanBoltzmann * kelvin * kelvin * kelvin * kelvin / std::numbers::pi;
}

namespace {

class BlackbodyNode final : public SpectrumNode {
 public:
  BlackbodyNode(double kelvin, bool normalized)
      : kelvin_(kelvin), scale_(normalized ? 1.0 / planck_radiance(wien_peak_nm(kelvin), kelvin) : 1.0) {}
  double eval(double nm) const override { return scale_ * planck_radiance(nm, kelvin_); }
  double max_value() const override { return scale_ * planck_radiance(wien_peak_nm(kelvin_), kelvin_); }
  std::string describe() const override {
    std::ostringstream s;
    s << (scale_ == 1.0 ? "blackbody " : "normalized blackbody ") << kelvin_ << " K";
    return s.str();
  }

 private:
  double kelvin_, scale_;
};

void check_temperature(double kelvin) {
  if (!std::isfinite(kelvin) || kelvin <= 0.0) {
    std::ostringstream s;
    s << "blackbody temperature is " << kelvin << " K, expected a finite value > 0";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

Spectrum blackbody_spectrum(double kelvin) {
  check_temperature(kelvin);
  return Spectrum(std::make_shared<BlackbodyNode>(kelvin, false));
}

Spectrum normalized_blackbody_spectrum(double kelvin) {
  check_temperature(kelvin);
  return Spectrum(std::make_shared<BlackbodyNode>(kelvin, true));
}

}  // namespace candela
