#include "materials/index_of_refraction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "spectral/wavelength_range.h"

namespace candela {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& detail) {
  throw std::invalid_argument(what + ": " + detail);
}

void require_finite(double v, const std::string& what, const char* parameter) {
  if (!std::isfinite(v)) {
    std::ostringstream m;
    m << parameter << " is " << v << "; expected a finite value";
    fail(what, m.str());
  }
}

}  // namespace

IndexOfRefraction IndexOfRefraction::constant(double n) {
  IndexOfRefraction r;
  r.kind_ = Kind::constant;
  r.a_ = n;
  r.validate("constant index of refraction");
  return r;
}

IndexOfRefraction IndexOfRefraction::cauchy(double a, double b_um2) {
  require_finite(a, "cauchy index of refraction", "A");
  require_finite(b_um2, "cauchy index of refraction", "B");
  IndexOfRefraction r;
  r.kind_ = Kind::cauchy;
  r.a_ = a;
  r.b_ = b_um2;
  r.validate("cauchy index of refraction");
  return r;
}

IndexOfRefraction IndexOfRefraction::sellmeier(std::vector<SellmeierTerm> terms, std::string name) {
  const std::string what = "sellmeier index of refraction" + (name.empty() ? std::string() : " (" + name + ")");
  if (terms.empty()) fail(what, "at least one term is needed");
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const std::string idx = std::to_string(i + 1);
    require_finite(terms[i].b, what, ("B" + idx).c_str());
    require_finite(terms[i].c_um2, what, ("C" + idx).c_str());
    if (terms[i].c_um2 < 0.0) {
      std::ostringstream m;
      m << "C" << idx << " is " << terms[i].c_um2 << " um^2; expected a value >= 0";
      fail(what, m.str());
    }
  }
  IndexOfRefraction r;
  r.kind_ = Kind::sellmeier;
  r.terms_ = std::move(terms);
  r.name_ = std::move(name);
  r.validate(what);
  return r;
}

IndexOfRefraction IndexOfRefraction::from_abbe(double nd, double vd) {
  const std::string what = "abbe-number index of refraction";
  require_finite(nd, what, "n_d");
  if (!(nd >= 1.0)) {
    std::ostringstream m;
    m << "n_d is " << nd << "; expected a value >= 1";
    fail(what, m.str());
  }
  if (std::isnan(vd) || !(vd > 0.0)) {
    std::ostringstream m;
    m << "V_d (abbe number) is " << vd << "; expected a value > 0";
    fail(what, m.str());
  }
  if (std::isinf(vd)) return constant(nd);
  // glTF KHR_materials_dispersion (KhronosGroup/glTF, extensions/2.0/Khronos/
  // KHR_materials_dispersion/README.md): B = (n_d - 1) / (V_d (lambda_F^-2 - lambda_C^-2)),
  // A = n_d - B / lambda_d^2, here with lambda in um so that B is in um^2.
  const double lf = kFraunhoferF * 1e-3, ld = kFraunhoferD * 1e-3, lc = kFraunhoferC * 1e-3;
  const double b = (nd - 1.0) / (vd * (1.0 / (lf * lf) - 1.0 / (lc * lc)));
  IndexOfRefraction r;
  r.kind_ = Kind::cauchy;
  r.b_ = b;
  r.a_ = nd - b / (ld * ld);
  r.floor_ = 1.0;  // the spec's n(lambda) = max(..., 1)
  std::ostringstream name;
  name << "n_d " << nd << ", V_d " << vd;
  r.name_ = name.str();
  r.validate(what);
  return r;
}

IndexOfRefraction IndexOfRefraction::from_gltf(double ior, double dispersion) {
  if (std::isnan(dispersion) || dispersion < 0.0 || std::isinf(dispersion)) {
    std::ostringstream m;
    m << "dispersion is " << dispersion << "; expected a finite value >= 0";
    fail("gltf index of refraction", m.str());
  }
  // KHR_materials_dispersion stores 20 / V_d; 0 means no dispersion.
  if (dispersion == 0.0) {
    require_finite(ior, "gltf index of refraction", "ior");
    return constant(ior);
  }
  return from_abbe(ior, 20.0 / dispersion);
}

double IndexOfRefraction::operator()(double nm) const {
  switch (kind_) {
    case Kind::constant:
      return a_;
    case Kind::cauchy: {
      // Cauchy's equation, two terms: n = A + B / lambda^2 (lambda in um).
      const double um = nm * 1e-3;
      return std::max(a_ + b_ / (um * um), floor_);
    }
    case Kind::sellmeier: {
      // Sellmeier's equation: n^2 = 1 + sum_i B_i lambda^2 / (lambda^2 - C_i) (lambda in um, C_i in um^2).
      const double l2 = nm * nm * 1e-6;
      double n2 = 1.0;
      for (const SellmeierTerm& t : terms_) n2 += t.b * l2 / (l2 - t.c_um2);
      return n2 > 0.0 ? std::sqrt(n2) : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return a_;
}

SampledSpectrum IndexOfRefraction::sample(const SampledWavelengths& lambda) const {
  SampledSpectrum s;
  for (int i = 0; i < SampledSpectrum::kSize; ++i) s[i] = static_cast<float>((*this)(lambda[i]));
  return s;
}

bool IndexOfRefraction::dispersive() const {
  switch (kind_) {
    case Kind::constant:
      return false;
    case Kind::cauchy:
      return b_ != 0.0;
    case Kind::sellmeier:
      return std::any_of(terms_.begin(), terms_.end(), [](const SellmeierTerm& t) { return t.b != 0.0; });
  }
  return false;
}

double IndexOfRefraction::abbe_number() const {
  // Abbe number V_d = (n_d - 1) / (n_F - n_C).
  const double d = (*this)(kFraunhoferF) - (*this)(kFraunhoferC);
  if (d == 0.0) return std::numeric_limits<double>::infinity();
  return ((*this)(kFraunhoferD) - 1.0) / d;
}

std::string IndexOfRefraction::describe() const {
  std::ostringstream s;
  switch (kind_) {
    case Kind::constant:
      s << "n " << a_;
      break;
    case Kind::cauchy:
      if (!name_.empty())
        s << "abbe (" << name_ << ")";
      else
        s << "cauchy A " << a_ << ", B " << b_ << " um^2";
      break;
    case Kind::sellmeier:
      s << "sellmeier" << (name_.empty() ? "" : " " + name_) << ", n_d " << (*this)(kFraunhoferD);
      break;
  }
  return s.str();
}

void IndexOfRefraction::validate(const std::string& what) const {
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 1.0) {
    const double n = (*this)(nm);
    if (!std::isfinite(n) || !(n > 0.0)) {
      std::ostringstream m;
      m << "n is " << n << " at " << nm << " nm; expected a finite value > 0";
      fail(what, m.str());
    }
  }
}

std::optional<IndexOfRefraction> named_glass(std::string_view name) {
  if (name == "BK7" || name == "N-BK7") {
    // Schott N-BK7, Sellmeier coefficients of the SCHOTT Zemax catalogue
    // 2017-01-20b (the Schott data sheet; n_d 1.5168, V_d 64.17), as given in
    // the refractiveindex.info database (polyanskiy/refractiveindex.info-database,
    // database/data-nk/glass/schott/N-BK7.yml at commit
    // 1e60d8e3d32f8bc202f1eb6bbcc53e1f841575f8, "formula 2": n^2 - 1 = sum B_i l^2 / (l^2 - C_i),
    // valid over 0.3-2.5 um).
    static const IndexOfRefraction bk7 = IndexOfRefraction::sellmeier(
        {{1.03961212, 0.00600069867}, {0.231792344, 0.0200179144}, {1.01046945, 103.560653}}, "N-BK7");
    return bk7;
  }
  if (name == "fused silica") {
    // I. H. Malitson, "Interspecimen comparison of the refractive index of fused
    // silica", J. Opt. Soc. Am. 55, 1205-1208 (1965), 20 C, as given in the
    // refractiveindex.info database (polyanskiy/refractiveindex.info-database,
    // database/data-nk/main/SiO2/Malitson.yml at commit
    // 1e60d8e3d32f8bc202f1eb6bbcc53e1f841575f8, "formula 1": n^2 - 1 = sum B_i l^2 / (l^2 - s_i^2)
    // with s_i in um, so C_i = s_i^2; valid over 0.21-6.7 um).
    static const IndexOfRefraction silica = IndexOfRefraction::sellmeier(
        {{0.6961663, 0.0684043 * 0.0684043}, {0.4079426, 0.1162414 * 0.1162414}, {0.8974794, 9.896161 * 9.896161}},
        "fused silica");
    return silica;
  }
  return std::nullopt;
}

void check_complex_ior(const ComplexIor& ior, const std::string& what) {
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 1.0) {
    const double eta = ior.eta(nm), k = ior.k(nm);
    if (!std::isfinite(eta) || !(eta > 0.0)) {
      std::ostringstream m;
      m << "eta is " << eta << " at " << nm << " nm; expected a finite value > 0";
      fail(what, m.str());
    }
    if (!std::isfinite(k) || k < 0.0) {
      std::ostringstream m;
      m << "k is " << k << " at " << nm << " nm; expected a finite value >= 0";
      fail(what, m.str());
    }
  }
}

}  // namespace candela
