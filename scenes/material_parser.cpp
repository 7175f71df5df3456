#include "scenes/material_parser.h"

#include "materials/blinn_phong.h"
#include "materials/conductor.h"
#include "materials/cook_torrance.h"
#include "materials/dielectric.h"
#include "materials/lafortune.h"
#include "materials/lambert.h"
#include "materials/metal_data.h"
#include "materials/microfacet_distribution.h"
#include "materials/mirror.h"
#include "materials/modified_blinn_phong.h"
#include "materials/modified_phong.h"
#include "materials/phong.h"
#include "materials/ward.h"
#include "scenes/spectrum_parser.h"

namespace candela {
namespace {

Spectrum reflectance(JsonObject& o, const std::string& key, double fallback) {
  const auto v = o.optional_raw(key);
  return v ? parse_spectrum(*v, SpectrumRole::reflectance, o.key_path(key), o.file()) : constant_spectrum(fallback);
}

// "ior": 1.5 | "BK7" | {"cauchy": [A, B]} | {"sellmeier": {"B": [...], "C": [...]}} (lambda in um, C in um^2).
IndexOfRefraction parse_ior(JsonObject& o, const std::string& key) {
  const nlohmann::json& v = o.raw(key);
  const std::string path = o.key_path(key);
  if (v.is_number()) return IndexOfRefraction::constant(json_number(v, path, o.file(), NumberRange::positive()));
  if (v.is_string()) {
    if (auto g = named_glass(v.get<std::string>())) return *g;
    o.fail(key, "an index of refraction: a number, \"BK7\", \"fused silica\", {\"cauchy\": [A, B]} or {\"sellmeier\": ...}");
  }
  JsonObject io(v, path, o.file());
  const std::string kind = io.one_of({"cauchy", "sellmeier", "abbe"}, true);
  if (kind == "cauchy") {
    const auto c = io.numbers("cauchy");
    if (c.size() != 2) io.fail("cauchy", "[A, B] (n = A + B / lambda^2, lambda in um)");
    io.finish();
    return IndexOfRefraction::cauchy(c[0], c[1]);
  }
  if (kind == "sellmeier") {
    JsonObject s = io.object("sellmeier");
    const auto b = s.numbers("B"), c = s.numbers("C", NumberRange::non_negative());
    if (b.size() != c.size() || b.empty()) s.fail("C", "as many C terms (um^2) as B terms");
    s.finish();
    io.finish();
    std::vector<SellmeierTerm> terms;
    for (std::size_t i = 0; i < b.size(); ++i) terms.push_back({b[i], c[i]});
    return IndexOfRefraction::sellmeier(std::move(terms));
  }
  const auto a = io.numbers("abbe", NumberRange::positive());
  if (a.size() != 2) io.fail("abbe", "[n_d, V_d]");
  io.finish();
  return IndexOfRefraction::from_abbe(a[0], a[1]);
}

// "metal": "Au" | "Ag" | "Cu" | "Al", or "eta" and "k" spectra.
ComplexIor parse_metal(JsonObject& o) {
  if (o.has("metal")) {
    const std::string name = o.string("metal");
    if (auto m = metal_ior(name)) return *m;
    o.fail("metal", "a measured metal: Au, Ag, Cu or Al");
  }
  ComplexIor ior{parse_spectrum(o.raw("eta"), SpectrumRole::emission, o.key_path("eta"), o.file()),
                 parse_spectrum(o.raw("k"), SpectrumRole::emission, o.key_path("k"), o.file())};
  return ior;
}

MicrofacetType parse_distribution(JsonObject& o) {
  const std::string name = o.string_or("distribution", "ggx");
  if (name != "ggx" && name != "beckmann") o.fail("distribution", "\"ggx\" or \"beckmann\"");
  return microfacet_type_from_name(name);
}

float parse_alpha(JsonObject& o) {
  return MicrofacetDistribution::alpha_from_roughness(static_cast<float>(o.number("roughness", {0.0, 1.0, true})));
}

}  // namespace

std::shared_ptr<const Bsdf> parse_material(JsonObject o) {
  const std::string type = o.string("type");
  std::shared_ptr<const Bsdf> result;
  try {
    if (type == "lambert") {
      result = std::make_shared<Lambert>(
          parse_spectrum(o.raw("reflectance"), SpectrumRole::reflectance, o.key_path("reflectance"), o.file()));
    } else if (type == "mirror") {
      result = std::make_shared<Mirror>(reflectance(o, "reflectance", 1.0));
    } else if (type == "phong" || type == "blinn_phong" || type == "modified_phong" || type == "modified_blinn_phong") {
      const Spectrum kd = reflectance(o, "kd", 0.0), ks = reflectance(o, "ks", 0.0);
      const double n = o.number("exponent", NumberRange::non_negative());
      const bool normalized = o.boolean_or("normalized", true);
      if (type == "phong") result = std::make_shared<Phong>(kd, ks, n, normalized);
      else if (type == "blinn_phong") result = std::make_shared<BlinnPhong>(kd, ks, n, normalized);
      else if (type == "modified_phong") result = std::make_shared<ModifiedPhong>(kd, ks, n, normalized);
      else result = std::make_shared<ModifiedBlinnPhong>(kd, ks, n, normalized);
    } else if (type == "ward") {
      const Spectrum kd = reflectance(o, "kd", 0.0), ks = reflectance(o, "ks", 0.0);
      const nlohmann::json& a = o.raw("alpha");
      if (a.is_array()) {
        const auto ax = o.numbers("alpha", NumberRange::positive());
        if (ax.size() != 2) o.fail("alpha", "a number or [alpha_x, alpha_y]");
        result = std::make_shared<Ward>(kd, ks, ax[0], ax[1]);
      } else {
        result = std::make_shared<Ward>(kd, ks, o.number("alpha", NumberRange::positive()));
      }
    } else if (type == "lafortune") {
      std::vector<LafortuneLobe> lobes;
      const auto list = o.array("lobes");
      for (std::size_t i = 0; i < list.size(); ++i) {
        JsonObject l(list[i], o.key_path("lobes") + "[" + std::to_string(i) + "]", o.file());
        const auto c = l.numbers("C");
        if (c.size() != 3) l.fail("C", "[Cx, Cy, Cz]");
        LafortuneLobe lobe;
        lobe.cx = c[0], lobe.cy = c[1], lobe.cz = c[2];
        lobe.n = l.number("n", NumberRange::non_negative());
        lobe.ks = reflectance(l, "ks", 1.0);
        l.finish();
        lobes.push_back(lobe);
      }
      result = std::make_shared<Lafortune>(reflectance(o, "kd", 0.0), std::move(lobes));
    } else if (type == "dielectric") {
      result = std::make_shared<Dielectric>(parse_ior(o, "ior"));
    } else if (type == "conductor") {
      const ComplexIor metal = parse_metal(o);
      if (o.has("roughness")) result = std::make_shared<Conductor>(metal, parse_distribution(o), parse_alpha(o));
      else result = std::make_shared<Conductor>(metal);
      o.optional_raw("distribution");
    } else if (type == "cook_torrance") {
      const MicrofacetType dist = parse_distribution(o);
      const float alpha = parse_alpha(o);
      const Spectrum kd = reflectance(o, "kd", 0.0);
      if (o.has("ior") && (o.has("metal") || o.has("eta"))) o.fail("ior", "either an ior (dielectric) or a metal, not both");
      if (o.has("ior")) result = std::make_shared<CookTorrance>(dist, alpha, parse_ior(o, "ior"), kd);
      else if (o.has("metal") || o.has("eta")) result = std::make_shared<CookTorrance>(dist, alpha, parse_metal(o), kd);
      else o.fail("ior", "an \"ior\" (dielectric Fresnel) or a \"metal\" / \"eta\" and \"k\" (conductor Fresnel)");
      o.optional_raw("metal"), o.optional_raw("eta"), o.optional_raw("k");
    } else {
      o.fail("type",
             "a material type (lambert, mirror, phong, blinn_phong, modified_phong, modified_blinn_phong, ward, "
             "lafortune, dielectric, conductor, cook_torrance)");
    }
  } catch (const std::invalid_argument& e) {
    throw SceneError(o.file() + ": " + o.path() + ": " + e.what());
  }
  o.finish();
  return result;
}

}  // namespace candela
