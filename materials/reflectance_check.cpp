#include "materials/reflectance_check.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "spectral/wavelength_range.h"

namespace candela {

void check_reflectance(const Spectrum& s, const std::string& what) {
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 1.0) {
    const double v = s(nm);
    if (!std::isfinite(v) || v < 0.0 || v > 1.0 + 1e-9) {
      std::ostringstream m;
      m << what << " is " << v << " at " << nm << " nm; expected a value in [0, 1]";
      throw std::invalid_argument(m.str());
    }
  }
}

}  // namespace candela
