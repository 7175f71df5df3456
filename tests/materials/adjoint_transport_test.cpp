// Importance-mode (adjoint) transport: the eval_importance / pdf_importance /
// sample_importance queries of every model (bsdf.h), the shading-normal
// correction and the particle scattering weight (adjoint_transport.h), and
// the dielectric's radiance / importance refraction weights.

#include "materials/adjoint_transport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/frame.h"
#include "materials/blinn_phong.h"
#include "materials/conductor.h"
#include "materials/cook_torrance.h"
#include "materials/dielectric.h"
#include "materials/fresnel.h"
#include "materials/glossy_lobe.h"
#include "materials/glossy_test_support.h"
#include "materials/lafortune.h"
#include "materials/lambert.h"
#include "materials/metal_data.h"
#include "materials/mirror.h"
#include "materials/modified_blinn_phong.h"
#include "materials/modified_phong.h"
#include "materials/phong.h"
#include "materials/ward.h"
#include "spectral/tabulated_spectrum.h"

namespace candela::test {
namespace {

constexpr double kPi = std::numbers::pi;

SampledWavelengths wavelengths() { return SampledWavelengths::sample_uniform(0.37); }

// A model seen in importance mode: sample / pdf / eval are sample_importance /
// pdf_importance / eval_importance, so the harness's checks of sample()
// against pdf() and eval() (chi-square, pdf integral, weight consistency)
// check the importance-mode queries.
class ImportanceMode final : public Bsdf {
 public:
  explicit ImportanceMode(std::shared_ptr<const Bsdf> bsdf) : bsdf_(std::move(bsdf)) {}
  SampledSpectrum eval(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& l) const override {
    return bsdf_->eval_importance(wo, wi, l);
  }
  float pdf(const glm::vec3& wo, const glm::vec3& wi, const SampledWavelengths& l) const override {
    return bsdf_->pdf_importance(wo, wi, l);
  }
  std::optional<BsdfSample> sample(const glm::vec3& wo, float u_lobe, const glm::vec2& u,
                                   SampledWavelengths& l) const override {
    return bsdf_->sample_importance(wo, u_lobe, u, l);
  }
  bool is_specular() const override { return bsdf_->is_specular(); }
  std::string describe() const override { return "importance mode of " + bsdf_->describe(); }

 private:
  std::shared_ptr<const Bsdf> bsdf_;
};

struct Model {
  NamedBsdf named;
  bool reciprocal = true;
};

// Every non-delta model of materials/, with moderate lobes (the per-model
// tests cover the extreme parameters in radiance mode).
std::vector<Model> non_delta_models() {
  const Spectrum kd = constant_spectrum(0.3), ks = constant_spectrum(0.6);
  std::vector<Model> m;
  m.push_back({{"lambert", std::make_shared<Lambert>(tabulated_spectrum({360, 830}, {0.2, 0.8}))}});
  m.push_back({{"phong n 10", std::make_shared<Phong>(kd, ks, 10.0)}, false});
  m.push_back({{"blinn_phong n 10", std::make_shared<BlinnPhong>(kd, ks, 10.0)}, false});
  m.push_back({{"modified_phong n 10", std::make_shared<ModifiedPhong>(kd, ks, 10.0)}});
  m.push_back({{"modified_blinn_phong n 10", std::make_shared<ModifiedBlinnPhong>(kd, ks, 10.0)}});
  m.push_back({{"ward (0.1, 0.4)", std::make_shared<Ward>(kd, ks, 0.1, 0.4)}});
  m.push_back({{"lafortune phong n 10 + retro n 3",
                std::make_shared<Lafortune>(kd, std::vector<LafortuneLobe>{
                                                    {constant_spectrum(0.5), -1.0, -1.0, 1.0, 10.0},
                                                    {constant_spectrum(0.2), 0.8, 0.8, 0.8, 3.0}})}});
  m.push_back({{"cook-torrance ggx 0.3 n 1.5 kd 0.5",
                std::make_shared<CookTorrance>(MicrofacetType::ggx, 0.3f, IndexOfRefraction::constant(1.5),
                                               constant_spectrum(0.5))}});
  m.push_back({{"cook-torrance beckmann 0.2 BK7 kd 0.4",
                std::make_shared<CookTorrance>(MicrofacetType::beckmann, 0.2f, *named_glass("BK7"),
                                               constant_spectrum(0.4))}});
  m.push_back({{"conductor Cu ggx 0.4", std::make_shared<Conductor>(*metal_ior("Cu"), MicrofacetType::ggx, 0.4f)}});
  return m;
}

std::vector<NamedBsdf> importance_views(const std::vector<Model>& models) {
  std::vector<NamedBsdf> out;
  for (const Model& m : models)
    out.push_back({m.named.label + " (importance)", std::make_shared<ImportanceMode>(m.named.bsdf)});
  return out;
}

glm::vec3 random_direction(TestRandom& rng) {
  return direction_from(2.0 * rng.uniform() - 1.0, 2.0 * kPi * rng.uniform());
}

// ---------------------------------------------------------------- the models

TEST(AdjointBsdf, EvalImportanceIsEvalWithTheDirectionsSwapped) {
  // f*(wo, wi) = f(wi, wo) for every pair, either side, either model; for the
  // reciprocal models that is also f(wo, wi) (to float rounding), for the
  // course's original Phong and Blinn-Phong it is not.
  const SampledWavelengths lambda = wavelengths();
  for (const Model& m : non_delta_models()) {
    TestRandom rng(101);
    double worst_symmetry = 0.0;
    int nonzero = 0;
    for (int s = 0; s < 20000; ++s) {
      const glm::vec3 wo = random_direction(rng), wi = random_direction(rng);
      const SampledSpectrum adj = m.named.bsdf->eval_importance(wo, wi, lambda);
      ASSERT_EQ(adj, m.named.bsdf->eval(wi, wo, lambda)) << m.named.label;
      const SampledSpectrum f = m.named.bsdf->eval(wo, wi, lambda);
      for (int k = 0; k < SampledSpectrum::kSize; ++k) {
        const double big = std::max(std::abs(double(f[k])), std::abs(double(adj[k])));
        if (big > 0.0) worst_symmetry = std::max(worst_symmetry, std::abs(double(f[k]) - adj[k]) / big), ++nonzero;
      }
    }
    EXPECT_GT(nonzero, 1000) << m.named.label;
    if (m.reciprocal)
      EXPECT_LT(worst_symmetry, 1e-5) << m.named.label;
    else
      EXPECT_GT(worst_symmetry, 0.5) << m.named.label;  // f(a, b) / f(b, a) = cos(a) / cos(b)
    std::cout << "[ adjoint  ] " << m.named.label << ": largest |f(wo, wi) - f*(wo, wi)| / f = " << worst_symmetry
              << "\n";
  }
}

TEST(AdjointBsdf, SampleImportanceMatchesPdfImportance) {
  // Chi-square of sample_importance() against pdf_importance() (Sidak-corrected
  // 1e-3 for the family), at the standard incidences on both sides.
  const std::vector<NamedBsdf> views = importance_views(non_delta_models());
  chi_square_family(views, standard_incidences(), wavelengths(), 7100, 100000, chi_square_grid(), grazing_grid());
}

TEST(AdjointBsdf, PdfImportanceIntegratesToTheReturnedFractionAndAtMostOne) {
  // By quadrature (fine grid, ~1e-5 for these lobes; 5e-6 for the grazing grid),
  // against the fraction of sample_importance() calls returning a direction.
  const std::vector<NamedBsdf> views = importance_views(non_delta_models());
  const double worst =
      pdf_integral_family(views, standard_incidences(), wavelengths(), 7300, 1e-4, fine_grid(), grazing_grid());
  EXPECT_LT(worst, 1e-2);
}

TEST(AdjointBsdf, SampleImportanceWeightIsEvalImportanceCosOverPdfImportance) {
  // weight() = eval_importance(wo, wi) |cos wi| / pdf_importance(wo, wi) to
  // 1e-4, pdf = pdf_importance to 1e-5, for every returned sample.
  const std::vector<NamedBsdf> views = importance_views(non_delta_models());
  sample_consistency_family(views, standard_incidences(), wavelengths(), 7500);
}

TEST(AdjointBsdf, DeltaModelsHaveNoImportanceDensity) {
  const SampledWavelengths lambda = wavelengths();
  const std::vector<NamedBsdf> deltas{
      {"mirror", std::make_shared<Mirror>(constant_spectrum(0.9))},
      {"dielectric 1.5", std::make_shared<Dielectric>(IndexOfRefraction::constant(1.5))},
      {"smooth conductor Au", std::make_shared<Conductor>(*metal_ior("Au"))}};
  const glm::vec3 wo = incident(30);
  for (const NamedBsdf& m : deltas) {
    const glm::vec3 mirror{-wo.x, -wo.y, wo.z};
    EXPECT_TRUE(m.bsdf->eval_importance(wo, mirror, lambda).is_black()) << m.label;
    EXPECT_EQ(m.bsdf->pdf_importance(wo, mirror, lambda), 0.0f) << m.label;
    SampledWavelengths l = lambda;
    const auto s = m.bsdf->sample_importance(wo, 0.01f, {0.5f, 0.5f}, l);
    ASSERT_TRUE(s) << m.label;
    EXPECT_TRUE(s->delta) << m.label;
  }
}

// ---------------------------------------------------------------- the dielectric

TEST(AdjointBsdf, DielectricRefractionRadianceWeightIsImportanceWeightOverEtaSquared) {
  // For the same query, sample() and sample_importance() refract to the same
  // wi with the same probability, and the radiance weight is the importance
  // weight over eta'^2 (eta' = BsdfSample::eta, the index of wi's side over
  // wo's). For the reversed query (from the refracted direction back) the
  // probability 1 - F is the same (Fresnel is reciprocal), so along one path
  // light -> wo side -> wi side -> camera, the camera path's radiance weight
  // (query from wi) is eta'^2 times the particle's importance weight (query
  // from wo): radiance is compressed into the smaller solid angle, power is not.
  int refracted = 0;
  for (const IndexOfRefraction& ior : {IndexOfRefraction::constant(1.5), *named_glass("BK7")}) {
    const Dielectric glass(ior);
    for (double side : {1.0, -1.0})
      for (double angle : {0.0, 20.0, 40.0, 60.0, 80.0}) {
        glm::vec3 wo = incident(angle);
        wo.z *= static_cast<float>(side);
        const float u_refract = 0.999f;  // above F for every angle here (below the critical angle)
        SampledWavelengths lr = wavelengths(), li = wavelengths();
        const auto r = glass.sample(wo, u_refract, {0.5f, 0.5f}, lr);
        const auto i = glass.sample_importance(wo, u_refract, {0.5f, 0.5f}, li);
        // From inside beyond the critical angle (~41 degrees) F = 1: total internal reflection.
        if (fresnel_dielectric(wo.z, static_cast<float>(ior(wavelengths()[0]))) >= u_refract) continue;
        ASSERT_TRUE(r && i) << angle << " " << side;
        ASSERT_FALSE(same_hemisphere(wo, r->wi)) << "refracted";
        EXPECT_EQ(r->wi, i->wi);
        EXPECT_EQ(r->pdf, i->pdf);
        EXPECT_EQ(r->eta, i->eta);
        EXPECT_NE(r->eta, 1.0f);
        const float e2 = r->eta * r->eta;
        for (int k = 0; k < SampledSpectrum::kSize; ++k) {
          EXPECT_NEAR(r->weight()[k], i->weight()[k] / e2, 1e-6f * i->weight()[k]);
          EXPECT_NEAR(r->f[k], i->f[k] / e2, 1e-6f * i->f[k]);
        }
        // The reversed query: from the refracted direction back through the interface.
        SampledWavelengths lb = li;  // the wavelengths the forward query left (dispersion terminates secondaries)
        const auto back = glass.sample(r->wi, u_refract, {0.5f, 0.5f}, lb);
        ASSERT_TRUE(back);
        ASSERT_FALSE(same_hemisphere(r->wi, back->wi));
        EXPECT_NEAR(back->wi.x, wo.x, 1e-5f);
        EXPECT_NEAR(back->wi.y, wo.y, 1e-5f);
        EXPECT_NEAR(back->wi.z, wo.z, 1e-5f);
        EXPECT_NEAR(back->eta * r->eta, 1.0f, 1e-6f);
        EXPECT_NEAR(back->pdf, i->pdf, 2e-5f) << "Fresnel transmittance from both sides";
        EXPECT_NEAR(back->weight()[0], e2 * i->weight()[0], 1e-5f * e2) << angle << " " << side;
        ++refracted;
      }
  }
  EXPECT_EQ(refracted, 2 * (5 + 3));  // per glass: every angle from outside, 0 to 40 degrees from inside
}

// ---------------------------------------------------------------- the correction

// A unit vector at polar angle theta_deg from n, toward the unit t (orthogonal to n).
glm::vec3 tilted(const glm::vec3& n, const glm::vec3& t, double theta_deg) {
  const double a = theta_deg * kPi / 180.0;
  return glm::normalize(static_cast<float>(std::cos(a)) * n + static_cast<float>(std::sin(a)) * t);
}

TEST(ShadingNormalCorrection, IsExactlyOneForAFlatSurface) {
  TestRandom rng(201);
  int tested = 0;
  for (int s = 0; s < 20000; ++s) {
    const glm::vec3 n = random_direction(rng), wo = random_direction(rng), wi = random_direction(rng);
    if (glm::dot(wo, n) == 0.0f || glm::dot(wi, n) == 0.0f) continue;
    ASSERT_EQ(shading_normal_correction(wo, wi, n, n), 1.0f);
    ASSERT_EQ(shading_normal_correction(wo, wi, n, -n), 1.0f);  // a mesh normal against the winding
    ++tested;
  }
  EXPECT_GT(tested, 19000);
}

TEST(ShadingNormalCorrection, IsTheVeachFactorAndSymmetricUnderOrientation) {
  const glm::vec3 ng{0.0f, 0.0f, 1.0f}, x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f};
  const glm::vec3 ns = tilted(ng, x, 20.0);
  TestRandom rng(202);
  int tested = 0;
  for (int s = 0; s < 20000; ++s) {
    const glm::vec3 wo = random_direction(rng), wi = random_direction(rng);
    const double og = glm::dot(wo, ng), os = glm::dot(wo, ns), ig = glm::dot(wi, ng), is = glm::dot(wi, ns);
    const float c = shading_normal_correction(wo, wi, ng, ns);
    ASSERT_TRUE(std::isfinite(c));
    if (og * os <= 0.0 || ig * is <= 0.0) {
      ASSERT_EQ(c, 0.0f);  // a leak: absorbed
      continue;
    }
    const double expected = std::abs(os) * std::abs(ig) / (std::abs(og) * std::abs(is));
    ASSERT_NEAR(c, expected, 1e-5 * expected);
    ASSERT_EQ(shading_normal_correction(-wo, wi, ng, ns), c);
    ASSERT_EQ(shading_normal_correction(wo, -wi, -ng, ns), c);
    ASSERT_EQ(shading_normal_correction(wo, wi, ng, -ns), c);
    ++tested;
  }
  EXPECT_GT(tested, 15000);
  // A direction reflected in the shading frame but transmitted geometrically,
  // and one in a tangent plane: 0, not a huge or infinite weight.
  const glm::vec3 wo = tilted(ng, y, 40.0);
  const glm::vec3 leak = tilted(ng, x, 95.0);  // below ng's plane, above ns's (tilted 20 degrees toward it)
  ASSERT_GT(glm::dot(leak, ns), 0.0f);
  EXPECT_FALSE(on_consistent_side(leak, ng, ns));
  EXPECT_TRUE(on_consistent_side(wo, ng, ns));
  EXPECT_EQ(shading_normal_correction(wo, leak, ng, ns), 0.0f);
  EXPECT_EQ(shading_normal_correction(leak, wo, ng, ns), 0.0f);
  EXPECT_EQ(shading_normal_correction(wo, y, ng, ns), 0.0f);  // in ng's tangent plane
  {
    // In the shading tangent plane, exactly (both components of ns45 are the same float).
    const glm::vec3 ns45 = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
    const glm::vec3 tangent45{-ns45.x, 0.0f, ns45.z};
    ASSERT_EQ(glm::dot(tangent45, ns45), 0.0f);
    EXPECT_EQ(shading_normal_correction(wo, tangent45, ng, ns45), 0.0f);
    EXPECT_EQ(shading_normal_correction(tangent45, wo, ng, ns45), 0.0f);
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(shading_normal_correction(wo, glm::vec3(nan), ng, ns), 0.0f);
  // Grazing geometrically, well inside the shading hemisphere: large, finite, exact.
  const glm::vec3 grazing = glm::normalize(glm::vec3(1.0f, 0.0f, 1e-30f));  // above ns (tilted toward +x)
  const float g = shading_normal_correction(grazing, wo, ng, ns);
  EXPECT_TRUE(std::isfinite(g));
  EXPECT_GT(g, 1e28f);
}

TEST(ShadingNormalCorrection, ParticleWeightIsTheSampleWeightTimesTheCorrection) {
  const glm::vec3 ng{0.0f, 0.0f, 1.0f};
  const glm::vec3 ns = tilted(ng, {1.0f, 0.0f, 0.0f}, 25.0);
  const Frame frame = Frame::from_normal(ns);
  const Phong phong(constant_spectrum(0.3), constant_spectrum(0.6), 10.0);
  const glm::vec3 wo_world = tilted(ng, glm::normalize(glm::vec3(0.3f, 1.0f, 0.0f)), 50.0);
  TestRandom rng(203);
  int nonzero = 0;
  for (int s = 0; s < 2000; ++s) {
    SampledWavelengths l = wavelengths();
    const SampleInput in = next_sample_input(rng);
    const auto bs = phong.sample_importance(frame.to_local(wo_world), in.u_lobe, in.u, l);
    if (!bs) continue;
    const glm::vec3 wi_world = frame.to_world(bs->wi);
    const SampledSpectrum w = particle_scattering_weight(*bs, wo_world, wi_world, ng, ns);
    const float c = shading_normal_correction(wo_world, wi_world, ng, ns);
    ASSERT_EQ(w, c == 0.0f ? SampledSpectrum(0.0f) : bs->weight() * c);
    nonzero += c > 0.0f;
  }
  EXPECT_GT(nonzero, 500);
  BsdfSample empty;
  EXPECT_TRUE(particle_scattering_weight(empty, wo_world, wo_world, ng, ns).is_black());
}

// ---------------------------------------------------------------- energy

// The reflected fraction of the power of a parallel beam arriving from wo
// (world) on a flat surface (normal ng) shaded with the tilted normal ns, per
// unit of incident power, at wavelength index 0, three ways:
//  * particle: photons from wo, scattered by sample_importance() in the
//    shading frame, mean of particle_scattering_weight() (or, uncorrected, of
//    weight() alone);
//  * radiance: the path tracer's transport, L(wr) = f(wr, wo) E |wo.ns|,
//    integrated over the outgoing wr with |wr.ng| (cosine-weighted about ng),
//    divided by the incident E |wo.ng|:  π f(wr, wo) |wo.ns| / |wo.ng| per sample.
// Outgoing directions below the geometric surface, or on the other side of
// the shading surface, carry nothing in both (the radiance estimator draws wr
// above ng, and eval is 0 across the shading surface).
struct EnergyEstimates {
  AlbedoEstimate particle, uncorrected, radiance;
};

EnergyEstimates reflected_fraction(const Bsdf& bsdf, const glm::vec3& wo_world, const glm::vec3& ng,
                                   const glm::vec3& ns, std::uint64_t seed, int samples) {
  const Frame frame = Frame::from_normal(ns);
  const Frame geometric = Frame::from_normal(ng);
  const glm::vec3 wo = frame.to_local(wo_world);
  const double og = std::abs(glm::dot(wo_world, ng)), os = std::abs(glm::dot(wo_world, ns));
  TestRandom rng(seed);
  MeanEstimator particle, uncorrected, radiance;
  for (int s = 0; s < samples; ++s) {
    {
      SampledWavelengths l = wavelengths();
      const SampleInput in = next_sample_input(rng);
      const auto bs = bsdf.sample_importance(wo, in.u_lobe, in.u, l);
      double w = 0.0, w_unc = 0.0;
      if (bs) {
        const glm::vec3 wi_world = frame.to_world(bs->wi);
        w = particle_scattering_weight(*bs, wo_world, wi_world, ng, ns)[0];
        // Uncorrected: the shading-frame weight, still without leaks (only the correction is missing).
        w_unc = on_consistent_side(wi_world, ng, ns) ? bs->weight()[0] : 0.0;
      }
      particle.add(w);
      uncorrected.add(w_unc);
    }
    {
      SampledWavelengths l = wavelengths();
      const glm::vec2 u(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform()));
      const glm::vec3 wr_world = geometric.to_world(sample_cosine_hemisphere_d(u));
      const glm::vec3 wr = frame.to_local(wr_world);
      radiance.add(kPi * bsdf.eval(wr, wo, l)[0] * os / og);
    }
  }
  return {{particle.mean(), particle.standard_error()},
          {uncorrected.mean(), uncorrected.standard_error()},
          {radiance.mean(), radiance.standard_error()}};
}

TEST(ShadingNormalCorrection, PhotonsReflectTheFluxTheRadianceTransportReflects) {
  // Lambertian rho with ns tilted by tau from ng. Exactly (derivation below),
  // the reflected fraction is rho |wo.ns| (1 + cos tau) / (2 |wo.ng|): the
  // path tracer's reflected radiance is rho / pi E |wo.ns| on the outgoing
  // directions above both surfaces, a lune of dihedral angle pi - tau, whose
  // projected solid angle about ng is ∫ wr.ng dwr = (pi / 2)(1 + cos tau)
  // (with wr = (cos a, sin a cos p, sin a sin p) around the lune's edge,
  // ∫ sin^2 a da = pi / 2 and ∫_0^{pi - tau} sin p dp = 1 + cos tau).
  // Photons must reproduce it; without the correction their mean is rho times
  // the fraction of lune-bound samples, many standard errors off.
  const double rho = 0.8;
  const Lambert lambert(constant_spectrum(rho));
  const glm::vec3 ng{0.0f, 0.0f, 1.0f}, x{1.0f, 0.0f, 0.0f}, y{0.0f, 1.0f, 0.0f};
  const int samples = 400000;
  std::uint64_t seed = 301;
  struct Config {
    double tau, theta_o;
    glm::vec3 toward;  // wo tilted from ng toward this
  };
  for (const Config& c : {Config{30.0, 60.0, x}, Config{30.0, 50.0, -x}, Config{30.0, 45.0, y},
                          Config{15.0, 80.0, x}, Config{45.0, 20.0, -x}}) {
    const glm::vec3 ns = tilted(ng, x, c.tau);
    const glm::vec3 wo = tilted(ng, c.toward, c.theta_o);
    ASSERT_TRUE(on_consistent_side(wo, ng, ns));
    const double expected = rho * std::abs(glm::dot(wo, ns)) * (1.0 + std::cos(c.tau * kPi / 180.0)) /
                            (2.0 * std::abs(glm::dot(wo, ng)));
    const EnergyEstimates e = reflected_fraction(lambert, wo, ng, ns, seed++, samples);
    const double z_particle = (e.particle.mean - expected) / e.particle.standard_error;
    const double z_radiance = (e.radiance.mean - expected) / std::max(e.radiance.standard_error, 1e-12);
    const double z_uncorrected = (e.uncorrected.mean - expected) / e.particle.standard_error;
    std::cout << "[ energy   ] lambert tau " << c.tau << " theta_o " << c.theta_o << ": exact " << expected
              << ", photons " << e.particle.mean << " +- " << e.particle.standard_error << " (z " << z_particle
              << "), radiance " << e.radiance.mean << " +- " << e.radiance.standard_error << " (z " << z_radiance
              << "), uncorrected photons " << e.uncorrected.mean << " (z " << z_uncorrected << ")\n";
    EXPECT_LT(std::abs(z_particle), 4.0);
    EXPECT_LT(std::abs(z_radiance), 4.0);
    EXPECT_GT(std::abs(z_uncorrected), 20.0);
  }
}

TEST(ShadingNormalCorrection, PhotonsAgreeWithRadianceForGlossyAndNonReciprocalModels) {
  // No closed form: the particle and radiance estimates (independent samples)
  // must agree within 4 combined standard errors, and the uncorrected photons
  // must not. Phong is not reciprocal: photons scattered with f(wo, wi) instead
  // of the adjoint f(wi, wo) would fail too (see the next test).
  const glm::vec3 ng{0.0f, 0.0f, 1.0f}, x{1.0f, 0.0f, 0.0f};
  const glm::vec3 ns = tilted(ng, x, 30.0);
  const glm::vec3 wo = tilted(ng, x, 65.0);
  const std::vector<NamedBsdf> models{
      {"modified_phong n 10", std::make_shared<ModifiedPhong>(constant_spectrum(0.3), constant_spectrum(0.6), 10.0)},
      {"phong n 10", std::make_shared<Phong>(constant_spectrum(0.3), constant_spectrum(0.6), 10.0)},
      {"ward (0.2, 0.3)", std::make_shared<Ward>(constant_spectrum(0.2), constant_spectrum(0.7), 0.2, 0.3)},
      {"cook-torrance ggx 0.3", std::make_shared<CookTorrance>(MicrofacetType::ggx, 0.3f,
                                                               IndexOfRefraction::constant(1.5),
                                                               constant_spectrum(0.5))}};
  std::uint64_t seed = 401;
  for (const NamedBsdf& m : models) {
    const EnergyEstimates e = reflected_fraction(*m.bsdf, wo, ng, ns, seed++, 400000);
    const double se = std::hypot(e.particle.standard_error, e.radiance.standard_error);
    const double z = (e.particle.mean - e.radiance.mean) / se;
    const double z_unc =
        (e.uncorrected.mean - e.radiance.mean) / std::hypot(e.uncorrected.standard_error, e.radiance.standard_error);
    std::cout << "[ energy   ] " << m.label << ": photons " << e.particle.mean << " +- " << e.particle.standard_error
              << ", radiance " << e.radiance.mean << " +- " << e.radiance.standard_error << " (z " << z
              << "), uncorrected photons " << e.uncorrected.mean << " (z " << z_unc << ")\n";
    EXPECT_LT(std::abs(z), 4.0) << m.label;
    EXPECT_GT(std::abs(z_unc), 20.0) << m.label;
  }
}

TEST(ShadingNormalCorrection, PhongPhotonsNeedTheAdjointToo) {
  // With the shading normal equal to the geometric one (no correction), Phong
  // photons scattered with the radiance-mode f(wo, wi) = sample() reflect a
  // different fraction than the radiance transport: the adjoint is what makes
  // them agree (the previous tests), not the correction alone.
  const glm::vec3 ng{0.0f, 0.0f, 1.0f};
  const glm::vec3 wo = tilted(ng, {1.0f, 0.0f, 0.0f}, 75.0);
  const Phong phong(constant_spectrum(0.0), constant_spectrum(1.0), 10.0);
  const EnergyEstimates e = reflected_fraction(phong, wo, ng, ng, 501, 200000);
  const AlbedoEstimate radiance_mode_photons = mean_over_samples(
      phong, wo, wavelengths(), 502, 200000, false,
      [](const std::optional<BsdfSample>& bs) { return bs ? double(bs->weight()[0]) : 0.0; });
  const double se = std::hypot(e.particle.standard_error, e.radiance.standard_error);
  const double z = (e.particle.mean - e.radiance.mean) / se;
  const double z_wrong = (radiance_mode_photons.mean - e.radiance.mean) /
                         std::hypot(radiance_mode_photons.standard_error, e.radiance.standard_error);
  std::cout << "[ energy   ] phong, flat, 75 deg: photons " << e.particle.mean << ", radiance " << e.radiance.mean
            << " (z " << z << "), photons with f(wo, wi) " << radiance_mode_photons.mean << " (z " << z_wrong << ")\n";
  EXPECT_LT(std::abs(z), 4.0);
  EXPECT_GT(std::abs(z_wrong), 20.0);
}

}  // namespace
}  // namespace candela::test
