#pragma once
// The checks every diffuse + glossy model (materials/diffuse_glossy_mixture.h:
// phong, blinn_phong, modified_phong, modified_blinn_phong, ward) passes, as
// GoogleTest typed test suites. A model's test file describes the model by a
// Case (its parameter grids, wavelengths and seeds; below) and instantiates
// the suites that apply, e.g.
//   INSTANTIATE_TYPED_TEST_SUITE_P(Phong, GlossyModel, PhongCase);
// The checks themselves are those of glossy_test_support.h:
//
//  * GlossyModel (every model): chi-square of sample() against pdf() at
//    significance 1e-3 for the whole grid (Sidak-corrected), the pdf integral
//    against the fraction of sample() calls that return a direction,
//    weight() = eval cos / pdf, the directional albedo <= 1 within 4 standard
//    errors and its exact value at normal incidence, finiteness at extreme
//    parameters and directions, and the load-time checks of kd and ks (and of
//    kd + ks <= 1 where the model claims energy conservation).
//  * ReciprocalGlossyModel: f(a, b) = f(b, a) to 1e-5 over the sampling grid.
//  * NonReciprocalGlossyModel (the course's original Phong and Blinn-Phong):
//    f(a, b) / f(b, a) = cos(a) / cos(b), so reciprocity FAILS; lit from a
//    grazing direction they reflect more than they receive; photons scatter
//    with the adjoint BSDF.
//  * CosinePowerModel (the course's cos^n models, Model(kd, ks, n, normalized)):
//    the pdf integral is exactly q1 + q2 P, P the part of the glossy lobe above
//    the surface; the glossy albedo peaks at normal incidence (the premise of
//    the normalisation); the exponent's load-time check; describe().
//
// A Case is a struct of static members:
//   using Model;                              the model class
//   kName                                     its name, the prefix of its error messages
//   lambda()                                  the path's wavelengths
//   kSeeds                                    a GlossySeeds: the seed of every check
//   sampling_models()                         the grid of the sampling and reciprocity checks
//   kPdfIntegralModels                        the entries of it whose pdf integral is checked
//   kThinAtGrazing                            lobes thin in azimuth at 85 degrees (half-vector
//                                             lobes): grazing_grid() there
//   albedo_models(), albedo_incidences()      the albedo check's grid (kd + ks = 1)
//   normal_incidence_albedos()                models with their exact albedo seen from the normal
//   extreme_models()                          the finiteness check's grid
//   construct(kd, ks)                         the model with valid other parameters
//   kConservesEnergy                          kd + ks <= 1 is checked at load
// NonReciprocalGlossyModel also needs make(kd, ks, n) and forward_albedo_from_normal()
// (the reflected fraction of light arriving along the normal, at n = 1);
// CosinePowerModel needs make(kd, ks, n, normalized), kDescription (what
// describe() starts with), exact_pdf_thetas() and above_surface_fraction(theta, n).
// CosinePowerCase supplies everything the four cos^n models share.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "materials/glossy_test_support.h"
#include "spectral/tabulated_spectrum.h"

namespace candela::test {

// The seeds of every check, so that each model keeps its own random streams.
struct GlossySeeds {
  std::uint64_t chi_square = 0, pdf_integral = 0, consistency = 0, albedo = 0, normal_albedo = 0, finiteness = 0;
  std::uint64_t reciprocity = 0;           // ReciprocalGlossyModel, NonReciprocalGlossyModel
  std::uint64_t forward = 0, adjoint = 0;  // NonReciprocalGlossyModel
  std::uint64_t albedo_peak = 0;           // CosinePowerModel
};

struct ExpectedAlbedo {
  NamedBsdf model;
  double albedo = 0.0;
};

inline std::optional<SphereGrid> grazing_grid_if(bool thin_at_grazing) {
  return thin_at_grazing ? std::optional<SphereGrid>(grazing_grid()) : std::nullopt;
}

// The pair of directions the formula tests evaluate: wo at 40 degrees, wi at
// 25 degrees near the mirror direction of wo.
inline glm::vec3 formula_wo() { return incident(40); }
inline glm::vec3 formula_wi() { return incident(25, false, 0.4 + std::numbers::pi + 0.2); }

// eval(wo, wi) is expected to 1e-6 relative, so is eval of the mirrored pair
// (both sides reflect); across the surface eval and pdf are 0.
inline void expect_eval(const Bsdf& bsdf, const glm::vec3& wo, const glm::vec3& wi, double expected,
                        const SampledWavelengths& lambda) {
  const glm::vec3 wo_b{wo.x, wo.y, -wo.z}, wi_b{wi.x, wi.y, -wi.z};
  EXPECT_NEAR(bsdf.eval(wo, wi, lambda)[0], expected, 1e-6 * expected) << bsdf.describe();
  EXPECT_NEAR(bsdf.eval(wo_b, wi_b, lambda)[0], expected, 1e-6 * expected) << bsdf.describe() << ", back side";
  EXPECT_TRUE(bsdf.eval(wo, wi_b, lambda).is_black()) << bsdf.describe();
  EXPECT_EQ(bsdf.pdf(wo, wi_b, lambda), 0.0f) << bsdf.describe();
}

// What the four cos^n models of the course share: a Case derives from
// CosinePowerCase<Model, whether its glossy lobe is sampled through the half vector>.
template <class M, bool kHalfVectorLobe>
struct CosinePowerCase {
  using Model = M;
  static constexpr bool kThinAtGrazing = kHalfVectorLobe;

  static std::shared_ptr<const Bsdf> make(double kd, double ks, double n, bool normalized = true) {
    return std::make_shared<M>(constant_spectrum(kd), constant_spectrum(ks), n, normalized);
  }
  static std::shared_ptr<const Bsdf> construct(Spectrum kd, Spectrum ks) {
    return std::make_shared<M>(std::move(kd), std::move(ks), 10.0);
  }
  // n in {1, 10, 100} with a diffuse + glossy mix and a pure glossy lobe, then the model's own.
  static std::vector<NamedBsdf> exponent_grid(const std::vector<NamedBsdf>& more) {
    std::vector<NamedBsdf> m;
    for (double n : {1.0, 10.0, 100.0}) {
      m.push_back({"kd 0.3 ks 0.6 n " + std::to_string(n), make(0.3, 0.6, n)});
      m.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
    }
    m.insert(m.end(), more.begin(), more.end());
    return m;
  }
  // Raw parameters at n = 10.
  static NamedBsdf raw(double kd, double ks) {
    std::ostringstream label;
    label << "raw kd " << kd << " ks " << ks << " n 10";
    return {label.str(), make(kd, ks, 10.0, false)};
  }
  // Spectrally varying kd and ks at n = 10.
  static NamedBsdf spectral() {
    return {"spectral kd/ks n 10", std::make_shared<M>(tabulated_spectrum({360, 830}, {0.1, 0.5}),
                                                       tabulated_spectrum({360, 830}, {0.8, 0.4}), 10.0)};
  }
  // n in {0, 1, 10, 100}, kd + ks = 1: the albedo is at most 1, and exactly 1 seen from the normal.
  static std::vector<NamedBsdf> albedo_models() {
    std::vector<NamedBsdf> models;
    for (double n : {0.0, 1.0, 10.0, 100.0}) {
      models.push_back({"kd 0 ks 1 n " + std::to_string(n), make(0.0, 1.0, n)});
      models.push_back({"kd 0.5 ks 0.5 n " + std::to_string(n), make(0.5, 0.5, n)});
    }
    return models;
  }
  static std::vector<glm::vec3> albedo_incidences() { return standard_incidences(); }
  static std::vector<ExpectedAlbedo> normal_incidence_albedos() {
    std::vector<ExpectedAlbedo> out;
    for (const NamedBsdf& m : albedo_models()) out.push_back({m, 1.0});  // the normalisation is exact there
    return out;
  }
  // n at 0, near 0 and large, normalized and raw.
  static std::vector<NamedBsdf> extreme_models() {
    std::vector<NamedBsdf> out;
    for (double n : {0.0, 1e-6, 1e4})
      for (bool normalized : {true, false}) {
        std::ostringstream label;
        label << "n " << n << (normalized ? " normalized" : " raw");
        out.push_back({label.str(), make(0.3, normalized ? 0.7 : 0.1, n, normalized)});
      }
    return out;
  }
  // Incidences where the part P of the glossy lobe above the surface is known
  // exactly, and P: for the lobe around the mirror direction, by an independent
  // 1D quadrature (glossy_test_support.h); through the half vector, from the
  // normal only: H beyond 45 degrees reflects below the surface, so
  // P = 1 - 2^{-(n+1)/2}.
  static std::vector<double> exact_pdf_thetas() {
    return kHalfVectorLobe ? std::vector<double>{0.0} : std::vector<double>{0.0, 30.0, 60.0, 85.0};
  }
  static double above_surface_fraction(double theta_deg, double n) {
    return kHalfVectorLobe ? 1.0 - std::pow(2.0, -(n + 1.0) / 2.0)
                           : cosine_lobe_above_fraction(theta_deg * std::numbers::pi / 180.0, n);
  }
};

// ---------------------------------------------------------------- every model

template <class Case>
class GlossyModel : public ::testing::Test {};
TYPED_TEST_SUITE_P(GlossyModel);

TYPED_TEST_P(GlossyModel, SamplingMatchesPdf) {
  using C = TypeParam;
  chi_square_family(C::sampling_models(), standard_incidences(), C::lambda(), C::kSeeds.chi_square, 100000,
                    chi_square_grid(), grazing_grid_if(C::kThinAtGrazing));
}

TYPED_TEST_P(GlossyModel, PdfIntegratesToTheNonAbsorbedFraction) {
  using C = TypeParam;
  // Against the fraction of sample() calls that return a direction (100k
  // samples per case; the quadrature error of fine_grid() is below 5e-4).
  const std::vector<NamedBsdf> models = C::sampling_models();
  std::vector<NamedBsdf> checked;
  for (std::size_t k : C::kPdfIntegralModels) checked.push_back(models.at(k));
  pdf_integral_family(checked, standard_incidences(), C::lambda(), C::kSeeds.pdf_integral, 5e-4, fine_grid(),
                      grazing_grid_if(C::kThinAtGrazing));
}

TYPED_TEST_P(GlossyModel, SampleWeightIsEvalCosOverPdf) {
  using C = TypeParam;
  sample_consistency_family(C::sampling_models(), standard_incidences(), C::lambda(), C::kSeeds.consistency);
}

TYPED_TEST_P(GlossyModel, AlbedoIsAtMostOneAndExactAtNormalIncidence) {
  using C = TypeParam;
  // The albedo the path tracer estimates, ∫ f(wo, wi) cos(wi) dwi.
  max_albedo_family(C::albedo_models(), C::albedo_incidences(), C::lambda(), C::kSeeds.albedo, 50000);
  std::uint64_t seed = C::kSeeds.normal_albedo;
  for (const ExpectedAlbedo& e : C::normal_incidence_albedos()) {
    const AlbedoEstimate a = albedo(*e.model.bsdf, incident(0), C::lambda(), 0, seed++, 50000);
    EXPECT_NEAR(a.mean, e.albedo, 4.0 * a.standard_error + 1e-6) << e.model.label;
  }
}

TYPED_TEST_P(GlossyModel, FiniteAndNonNegativeAtExtremes) {
  using C = TypeParam;
  for (const NamedBsdf& m : C::extreme_models())
    EXPECT_EQ(finiteness_failure(*m.bsdf, C::lambda(), C::kSeeds.finiteness), "") << m.label;
}

TYPED_TEST_P(GlossyModel, RejectsInvalidReflectances) {
  using C = TypeParam;
  const std::string name = C::kName;
  const Spectrum half = constant_spectrum(0.5);
  expect_invalid([&] { C::construct(constant_spectrum(1.2), half); }, {name, "kd"});
  expect_invalid([&] { C::construct(half, constant_spectrum(-0.1)); }, {name, "ks"});
  expect_invalid(
      [&] { C::construct(half, tabulated_spectrum({360, 830}, {0.5, -0.2}, Extrapolation::zero, false)); },
      {name + ": ks is", "nm"});
  if constexpr (C::kConservesEnergy) {
    expect_invalid([&] { C::construct(constant_spectrum(0.6), constant_spectrum(0.6)); },
                   {name + ": kd + ks = 1.2 at 360 nm exceeds 1 (energy conservation)"});
    // The sum is checked wavelength by wavelength: 1.2 only at 830 nm.
    expect_invalid([&] { C::construct(tabulated_spectrum({360, 829, 830}, {0.1, 0.1, 0.6}), constant_spectrum(0.6)); },
                   {name + ": kd + ks", "830 nm", "energy conservation"});
  } else {
    // kd + ks > 1 is allowed: the model claims no conservation.
    EXPECT_NO_THROW(C::construct(constant_spectrum(0.6), constant_spectrum(0.8)));
  }
}

REGISTER_TYPED_TEST_SUITE_P(GlossyModel, SamplingMatchesPdf, PdfIntegratesToTheNonAbsorbedFraction,
                            SampleWeightIsEvalCosOverPdf, AlbedoIsAtMostOneAndExactAtNormalIncidence,
                            FiniteAndNonNegativeAtExtremes, RejectsInvalidReflectances);

// ---------------------------------------------------------- reciprocal models

template <class Case>
class ReciprocalGlossyModel : public ::testing::Test {};
TYPED_TEST_SUITE_P(ReciprocalGlossyModel);

TYPED_TEST_P(ReciprocalGlossyModel, IsReciprocal) {
  using C = TypeParam;
  for (const NamedBsdf& m : C::sampling_models())
    EXPECT_LE(max_reciprocity_error(*m.bsdf, C::lambda(), C::kSeeds.reciprocity), 1e-5) << m.label;
}

REGISTER_TYPED_TEST_SUITE_P(ReciprocalGlossyModel, IsReciprocal);

// ------------------------------------------- the course's original (non-reciprocal) models

template <class Case>
class NonReciprocalGlossyModel : public ::testing::Test {};
TYPED_TEST_SUITE_P(NonReciprocalGlossyModel);

TYPED_TEST_P(NonReciprocalGlossyModel, IsNotReciprocal) {
  using C = TypeParam;
  // f(a, b) / f(b, a) = cos(a) / cos(b) for the glossy part (the 1 / (N . Ψ) factor).
  const auto bsdf = C::make(0.0, 1.0, 10.0);
  const glm::vec3 a = incident(10), b = incident(70, false, 0.4 + std::numbers::pi);
  const double ratio = bsdf->eval(a, b, C::lambda())[0] / bsdf->eval(b, a, C::lambda())[0];
  EXPECT_NEAR(ratio, a.z / b.z, 1e-5 * ratio);
  EXPECT_GT(max_reciprocity_error(*bsdf, C::lambda(), C::kSeeds.reciprocity), 0.5);
}

TYPED_TEST_P(NonReciprocalGlossyModel, IsNotEnergyConserving) {
  using C = TypeParam;
  // Lit from wi, the reflected fraction ∫ f(wo, wi) cos(wo) dwo grows as
  // 1 / cos(wi) (for Phong at n = 1: ks (n + 1) / (2 pi) B(1, 3/2) / cos(wi)
  // -> 0.212 / cos(wi) as wi approaches the horizon). Above 1 at 85 degrees.
  const auto bsdf = C::make(0.0, 1.0, 1.0);
  const double grazing = forward_albedo(*bsdf, incident(85), C::lambda(), 0);
  const double normal = forward_albedo(*bsdf, incident(0), C::lambda(), 0);
  std::cout << "[ " << std::left << std::setw(8) << C::kName
            << " ] reflected fraction of light from 85 deg: " << grazing << ", from the normal: " << normal << "\n";
  EXPECT_GT(grazing, 1.5);
  EXPECT_NEAR(normal, C::forward_albedo_from_normal(), 1e-4);
  // Photons scatter with the adjoint (sample_importance): their mean weight is that same fraction.
  const AlbedoEstimate photon = importance_albedo(*bsdf, incident(85), C::lambda(), C::kSeeds.forward);
  EXPECT_NEAR(photon.mean, grazing, 4.0 * photon.standard_error + 1e-3 * grazing);
}

TYPED_TEST_P(NonReciprocalGlossyModel, PhotonsScatterWithTheAdjoint) {
  using C = TypeParam;
  std::uint64_t seed = C::kSeeds.adjoint;
  for (const NamedBsdf& m : C::sampling_models())
    for (const glm::vec3& wo : standard_incidences()) {
      TestRandom rng(seed++);
      for (int s = 0; s < 200; ++s) {
        SampledWavelengths l = C::lambda();
        const SampleInput in = next_sample_input(rng);
        const auto bs = m.bsdf->sample_importance(wo, in.u_lobe, in.u, l);
        if (!bs) continue;
        EXPECT_EQ(bs->f, m.bsdf->eval(bs->wi, wo, l)) << m.label;
        EXPECT_FLOAT_EQ(bs->pdf, m.bsdf->pdf(wo, bs->wi, l)) << m.label;
      }
    }
}

REGISTER_TYPED_TEST_SUITE_P(NonReciprocalGlossyModel, IsNotReciprocal, IsNotEnergyConserving,
                            PhotonsScatterWithTheAdjoint);

// ------------------------------------------------------ the course's cos^n models

template <class Case>
class CosinePowerModel : public ::testing::Test {};
TYPED_TEST_SUITE_P(CosinePowerModel);

TYPED_TEST_P(CosinePowerModel, PdfIntegralIsTheAboveSurfaceFraction) {
  using C = TypeParam;
  // Exactly q1 + q2 P on both sides (agreement to 2e-5: the quadrature error).
  double worst = 0.0;
  for (double n : {1.0, 10.0, 100.0})
    for (double theta : C::exact_pdf_thetas())
      for (bool lower : {false, true}) {
        const double expected = 0.3 + 0.6 * C::above_surface_fraction(theta, n);
        const double integral = pdf_integral(*C::make(0.3, 0.6, n), incident(theta, lower), C::lambda(), fine_grid());
        EXPECT_NEAR(integral, expected, 2e-5) << "n " << n << " theta " << theta << (lower ? " back side" : "");
        worst = std::max(worst, std::abs(integral - expected));
      }
  std::cout << "[ pdf int  ] worst |integral - (q1 + q2 P)| = " << worst << "\n";
}

TYPED_TEST_P(CosinePowerModel, GlossyAlbedoPeaksAtNormalIncidence) {
  using C = TypeParam;
  // The premise of the normalisation (and, for the modified models, of the
  // energy condition kd + ks <= 1): for every n the glossy albedo is largest
  // at normal incidence (Lafortune & Willems 1994 for the Phong lobe).
  std::uint64_t seed = C::kSeeds.albedo_peak;
  for (double n : {0.5, 2.0, 5.0, 1000.0}) {
    const auto bsdf = C::make(0.0, 1.0, n);
    const AlbedoEstimate a0 = albedo(*bsdf, incident(0), C::lambda(), 0, seed++, 50000);
    for (double theta : {10.0, 45.0, 80.0}) {
      const AlbedoEstimate a = albedo(*bsdf, incident(theta), C::lambda(), 0, seed++, 50000);
      EXPECT_LT(a.mean, a0.mean + 4.0 * (a.standard_error + a0.standard_error)) << "n " << n << " theta " << theta;
    }
  }
}

TYPED_TEST_P(CosinePowerModel, RejectsInvalidExponents) {
  using C = TypeParam;
  using Model = typename C::Model;
  const std::string name = C::kName;
  const Spectrum half = constant_spectrum(0.5);
  for (bool normalized : {true, false})
    for (double n : {-1.0, std::nan(""), double(INFINITY), 2e6})
      expect_invalid([&] { Model(half, half, n, normalized); }, {name, "n"});
  // Raw parameters do not claim conservation.
  EXPECT_NO_THROW(Model(constant_spectrum(0.6), constant_spectrum(0.6), 10, false));
}

TYPED_TEST_P(CosinePowerModel, DescribeNamesTheModelItsClaimsAndItsParameterisation) {
  using C = TypeParam;
  EXPECT_EQ(C::make(0.3, 0.6, 10)->describe().rfind(C::kDescription, 0), 0u);
  EXPECT_NE(C::make(0.3, 0.6, 10, false)->describe().find("raw"), std::string::npos);
}

REGISTER_TYPED_TEST_SUITE_P(CosinePowerModel, PdfIntegralIsTheAboveSurfaceFraction,
                            GlossyAlbedoPeaksAtNormalIncidence, RejectsInvalidExponents,
                            DescribeNamesTheModelItsClaimsAndItsParameterisation);

}  // namespace candela::test
