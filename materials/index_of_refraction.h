#pragma once
// Index of refraction models: the real index n(lambda) of a dielectric
// (constant, Cauchy, Sellmeier, the glTF Abbe-number form, named glasses) and
// the complex index eta + i k of a conductor.
//
// Every index is RELATIVE: that of the medium on the side opposite the surface
// normal ("inside") over that of the side the normal points to ("outside",
// usually air, taken as 1). Wavelengths are in nm at the interface; the Cauchy
// and Sellmeier coefficients use micrometres, as optical catalogues do.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/sampled_spectrum.h"
#include "spectral/sampled_wavelengths.h"
#include "spectral/spectrum.h"

namespace candela {

// Fraunhofer lines used to define the Abbe number V_d = (n_d - 1) / (n_F - n_C),
// with the values given by the glTF KHR_materials_dispersion specification
// (KhronosGroup/glTF, extensions/2.0/Khronos/KHR_materials_dispersion/README.md).
inline constexpr double kFraunhoferF = 486.1;  // nm, hydrogen F line (blue)
inline constexpr double kFraunhoferD = 587.6;  // nm, helium d line (centre)
inline constexpr double kFraunhoferC = 656.3;  // nm, hydrogen C line (red)

struct SellmeierTerm {
  double b = 0.0;       // dimensionless oscillator strength B_i
  double c_um2 = 0.0;   // resonance C_i = lambda_i^2, in um^2
};

class IndexOfRefraction {
 public:
  // Each factory throws std::invalid_argument (naming the model and the
  // parameter) unless n(lambda) is finite and > 0 at every nm of
  // [kLambdaMin, kLambdaMax] and the coefficients are finite.
  static IndexOfRefraction constant(double n);
  // Cauchy's equation (two terms): n = A + B / lambda^2, lambda in um, B in um^2.
  static IndexOfRefraction cauchy(double a, double b_um2);
  // Sellmeier's equation: n^2 = 1 + sum_i B_i lambda^2 / (lambda^2 - C_i),
  // lambda in um, C_i in um^2 (C_i >= 0; no pole may fall in the transported range).
  static IndexOfRefraction sellmeier(std::vector<SellmeierTerm> terms, std::string name = "");
  // From the index n_d at the d line and the Abbe number V_d, the two-term
  // Cauchy fit of glTF KHR_materials_dispersion:
  //   B = (n_d - 1) / (V_d (lambda_F^-2 - lambda_C^-2)),  A = n_d - B / lambda_d^2,
  //   n(lambda) = max(A + B / lambda^2, 1)  (the spec's clamp to 1).
  // V_d must be > 0; +infinity means no dispersion (a constant n_d).
  static IndexOfRefraction from_abbe(double nd, double vd);
  // The glTF parameters: ior (KHR_materials_ior) and dispersion = 20 / V_d
  // (KHR_materials_dispersion; 0, the default, means no dispersion).
  static IndexOfRefraction from_gltf(double ior, double dispersion);

  double operator()(double nm) const;
  SampledSpectrum sample(const SampledWavelengths& lambda) const;
  // True if n varies with the wavelength (refraction then depends on it).
  bool dispersive() const;
  // (n_d - 1) / (n_F - n_C); +infinity for a non-dispersive index.
  double abbe_number() const;
  std::string describe() const;

 private:
  enum class Kind { constant, cauchy, sellmeier };
  IndexOfRefraction() = default;
  void validate(const std::string& what) const;

  Kind kind_ = Kind::constant;
  double a_ = 1.0, b_ = 0.0;  // constant: a_; Cauchy: A, B
  double floor_ = 0.0;        // lower clamp of a Cauchy index (1 for the glTF form)
  std::vector<SellmeierTerm> terms_;
  std::string name_;
};

// "BK7" (alias "N-BK7": Schott N-BK7) and "fused silica" (Malitson 1965), as
// Sellmeier fits; nullopt for an unknown name.
std::optional<IndexOfRefraction> named_glass(std::string_view name);

// The complex index of refraction eta + i k of a conductor relative to the
// outside medium, as spectra over wavelength in nm (eta > 0, k >= 0).
struct ComplexIor {
  Spectrum eta;
  Spectrum k;
};

// Throws std::invalid_argument naming what (e.g. "conductor") unless eta is
// finite and > 0 and k finite and >= 0 at every nm of [kLambdaMin, kLambdaMax].
void check_complex_ior(const ComplexIor& ior, const std::string& what);

}  // namespace candela
