// Cost of eval and sample per reflection model (ns per call), so regressions show.
//
// Run: build/bench/candela_materials_bench

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "scenes/material_parser.h"
#include "spectral/sampled_wavelengths.h"

namespace candela::bench {
namespace {

struct Model {
  const char* name;
  const char* json;
};

const Model kModels[] = {
    {"lambert", R"({"type": "lambert", "reflectance": 0.5})"},
    {"mirror", R"({"type": "mirror"})"},
    {"phong", R"({"type": "phong", "kd": 0.3, "ks": 0.4, "exponent": 30})"},
    {"blinn_phong", R"({"type": "blinn_phong", "kd": 0.3, "ks": 0.4, "exponent": 30})"},
    {"modified_phong", R"({"type": "modified_phong", "kd": 0.3, "ks": 0.4, "exponent": 30})"},
    {"modified_blinn_phong", R"({"type": "modified_blinn_phong", "kd": 0.3, "ks": 0.4, "exponent": 30})"},
    {"ward", R"({"type": "ward", "kd": 0.3, "ks": 0.4, "alpha": [0.1, 0.3]})"},
    {"lafortune", R"({"type": "lafortune", "kd": 0.3, "lobes": [{"C": [-0.8, -0.8, 0.9], "n": 20, "ks": 0.5}]})"},
    {"cook_torrance_ggx", R"({"type": "cook_torrance", "roughness": 0.4, "kd": 0.4, "ior": 1.5})"},
    {"cook_torrance_beckmann", R"({"type": "cook_torrance", "roughness": 0.4, "distribution": "beckmann", "metal": "Au"})"},
    {"conductor_rough", R"({"type": "conductor", "metal": "Cu", "roughness": 0.3})"},
    {"dielectric_bk7", R"({"type": "dielectric", "ior": "BK7"})"},
};

std::shared_ptr<const Bsdf> make(int i) {
  const auto j = nlohmann::json::parse(kModels[i].json);
  return parse_material(JsonObject(j, "materials.bench", "bench"));
}

void BM_Eval(benchmark::State& state) {
  const auto bsdf = make(static_cast<int>(state.range(0)));
  state.SetLabel(kModels[state.range(0)].name);
  const auto lambda = SampledWavelengths::sample_visible(0.3);
  const glm::vec3 wo = glm::normalize(glm::vec3(0.3f, 0.1f, 0.9f));
  std::vector<glm::vec3> wis;
  for (int k = 0; k < 64; ++k) {
    const float t = static_cast<float>(k);
    wis.push_back(glm::normalize(glm::vec3(0.01f * t - 0.3f, 0.2f - 0.005f * t, 0.7f)));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bsdf->eval(wo, wis[k], lambda));
    benchmark::DoNotOptimize(bsdf->pdf(wo, wis[k], lambda));
    k = (k + 1) & 63;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_Sample(benchmark::State& state) {
  const auto bsdf = make(static_cast<int>(state.range(0)));
  state.SetLabel(kModels[state.range(0)].name);
  const glm::vec3 wo = glm::normalize(glm::vec3(0.3f, 0.1f, 0.9f));
  float u = 0.1234f;
  for (auto _ : state) {
    auto lambda = SampledWavelengths::sample_visible(0.3);
    u = u + 0.61803398f;
    u -= static_cast<float>(static_cast<int>(u));
    benchmark::DoNotOptimize(bsdf->sample(wo, u, {u, 1.0f - u}, lambda));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

BENCHMARK(BM_Eval)->DenseRange(0, static_cast<int>(std::size(kModels)) - 1);
BENCHMARK(BM_Sample)->DenseRange(0, static_cast<int>(std::size(kModels)) - 1);

}  // namespace
}  // namespace candela::bench

BENCHMARK_MAIN();
