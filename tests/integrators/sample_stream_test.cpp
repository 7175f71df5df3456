#include "integrators/sample_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "integrators/renderer.h"
#include "scenes/scene_loader.h"

namespace candela {
namespace {

// One value of each of a path's first sample sets, as the path tracer draws them: the pixel offset, the
// wavelength, then per vertex the light choice (1-D), the light position (2-D), the BSDF lobe (1-D), its
// direction (2-D) and the roulette (1-D).
struct PathSamples {
  glm::vec2 pixel;
  double wavelength;
  std::vector<float> one_d;
  std::vector<glm::vec2> two_d;
};

PathSamples draw(SampleStream s, int vertices) {
  PathSamples p{s.pixel_offset(), s.wavelength_u(), {}, {}};
  for (int depth = 0; depth < vertices; ++depth) {
    s.begin_vertex(depth);
    p.one_d.push_back(s.next_1d());
    p.two_d.push_back(s.next_2d());
    p.one_d.push_back(s.next_1d());
    p.two_d.push_back(s.next_2d());
    p.one_d.push_back(s.next_1d());
  }
  return p;
}

// The 24-bit fixed-point value of a float sample in [0, 1).
std::uint32_t fixed24(double u) { return static_cast<std::uint32_t>(u * 0x1.0p24); }

bool is_net(const std::vector<glm::vec2>& points, int k) {
  for (int a = 0; a <= k; ++a) {
    const int b = k - a;
    std::vector<int> count(std::size_t{1} << k, 0);
    for (const glm::vec2& p : points) ++count[(static_cast<std::size_t>(fixed24(p.x) >> (24 - a)) << b) | (fixed24(p.y) >> (24 - b))];
    for (int c : count)
      if (c != 1) return false;
  }
  return true;
}

bool is_stratified(const std::vector<double>& values, int k) {
  std::vector<int> count(std::size_t{1} << k, 0);
  for (double u : values) ++count[fixed24(u) >> (24 - k)];
  for (int c : count)
    if (c != 1) return false;
  return true;
}

// A pixel's first 2^k samples are a (0, k, 2)-net in every 2-D set and stratified in every 1-D set, for several
// pixels and seeds.
TEST(SampleStream, OwenSobolSetsAreStratifiedOverAPixelsSamples) {
  constexpr int kVertices = 3;
  for (std::uint64_t seed : {0u, 1u, 12345u})
    for (std::uint64_t pixel : {0u, 1u, 77u, 1u << 20})
      for (int k : {1, 4, 7, 10}) {
        std::vector<PathSamples> samples;
        for (std::uint64_t i = 0; i < (1u << k); ++i)
          samples.push_back(draw(SampleStream(seed, pixel, i, SamplerKind::owen_sobol), kVertices));
        std::vector<glm::vec2> pixel_offsets;
        std::vector<double> wavelengths;
        for (const auto& s : samples) pixel_offsets.push_back(s.pixel), wavelengths.push_back(s.wavelength);
        EXPECT_TRUE(is_net(pixel_offsets, k)) << "pixel offset, k " << k;
        EXPECT_TRUE(is_stratified(wavelengths, k)) << "wavelength, k " << k;
        for (std::size_t d = 0; d < samples[0].two_d.size(); ++d) {
          std::vector<glm::vec2> set;
          for (const auto& s : samples) set.push_back(s.two_d[d]);
          EXPECT_TRUE(is_net(set, k)) << "2-D set " << d << ", k " << k << ", pixel " << pixel << ", seed " << seed;
        }
        for (std::size_t d = 0; d < samples[0].one_d.size(); ++d) {
          std::vector<double> set;
          for (const auto& s : samples) set.push_back(s.one_d[d]);
          EXPECT_TRUE(is_stratified(set, k)) << "1-D set " << d << ", k " << k;
        }
      }
}

// Two sets of one pixel, and one set of two pixels, are independent randomisations: the 2^10-sample estimates
// of the correlation of their values are within 4 sigma (1 / sqrt(N)) of 0.
TEST(SampleStream, OwenSobolSetsAndPixelsAreDecorrelated) {
  constexpr int N = 1024;
  double sxy_sets = 0.0, sxy_pixels = 0.0, sxy_dims = 0.0;
  for (int i = 0; i < N; ++i) {
    const PathSamples a = draw(SampleStream(3, 10, i, SamplerKind::owen_sobol), 2);
    const PathSamples b = draw(SampleStream(3, 11, i, SamplerKind::owen_sobol), 2);
    // Uniform on [0, 1): centred, variance 1/12.
    sxy_sets += (a.two_d[0].x - 0.5) * (a.two_d[2].x - 0.5) * 12.0;
    sxy_pixels += (a.two_d[1].y - 0.5) * (b.two_d[1].y - 0.5) * 12.0;
    sxy_dims += (a.one_d[0] - 0.5) * (a.one_d[1] - 0.5) * 12.0;
  }
  const double bound = 4.0 / std::sqrt(static_cast<double>(N));
  EXPECT_LT(std::abs(sxy_sets / N), bound);
  EXPECT_LT(std::abs(sxy_pixels / N), bound);
  EXPECT_LT(std::abs(sxy_dims / N), bound);
}

// begin_vertex fixes what a set means: the values of vertex 2 are the same whatever vertices 0 and 1 drew.
TEST(SampleStream, BeginVertexFixesTheSetsOfAVertex) {
  SampleStream a(5, 3, 9, SamplerKind::owen_sobol), b(5, 3, 9, SamplerKind::owen_sobol);
  a.begin_vertex(0);
  a.next_1d();
  a.next_2d();
  a.begin_vertex(1);
  a.next_2d();
  b.begin_vertex(0);
  b.next_1d();
  b.next_1d();
  b.next_2d();
  b.next_2d();
  a.begin_vertex(2);
  b.begin_vertex(2);
  EXPECT_EQ(a.next_1d(), b.next_1d());
  const glm::vec2 ua = a.next_2d(), ub = b.next_2d();
  EXPECT_EQ(ua.x, ub.x);
  EXPECT_EQ(ua.y, ub.y);
  // Consecutive sets of a vertex differ.
  SampleStream c(5, 3, 9, SamplerKind::owen_sobol);
  c.begin_vertex(0);
  EXPECT_NE(c.next_1d(), c.next_1d());
}

// prefetch is a hint: whichever sets are prefetched (the ones drawn next, others, more than are kept, the same
// twice, none), every value drawn is the one drawn without it, for both samplers.
TEST(SampleStream, PrefetchChangesNoValue) {
  const std::vector<std::vector<int>> plans = {{}, {2, 4}, {4, 2}, {1, 2, 3, 4, 5}, {3}, {6, 7}, {2, 2}, {5}};
  for (SamplerKind kind : {SamplerKind::owen_sobol, SamplerKind::independent_lattice}) {
    for (std::uint64_t index : {0u, 1u, 77u, 1023u}) {
      const PathSamples plain = draw(SampleStream(21, 5, index, kind), 4);
      for (const std::vector<int>& plan : plans) {
        SampleStream s(21, 5, index, kind);
        PathSamples p{s.pixel_offset(), s.wavelength_u(), {}, {}};
        for (int depth = 0; depth < 4; ++depth) {
          s.begin_vertex(depth);
          for (int offset : plan) s.prefetch(offset);
          p.one_d.push_back(s.next_1d());
          p.two_d.push_back(s.next_2d());
          p.one_d.push_back(s.next_1d());
          p.two_d.push_back(s.next_2d());
          p.one_d.push_back(s.next_1d());
        }
        SCOPED_TRACE(testing::Message() << "plan of " << plan.size() << " sets, index " << index);
        EXPECT_EQ(p.pixel.x, plain.pixel.x);
        EXPECT_EQ(p.pixel.y, plain.pixel.y);
        EXPECT_EQ(p.wavelength, plain.wavelength);
        ASSERT_EQ(p.one_d.size(), plain.one_d.size());
        for (std::size_t i = 0; i < p.one_d.size(); ++i)
          EXPECT_EQ(p.one_d[i], plain.one_d[i]) << i;
        for (std::size_t i = 0; i < p.two_d.size(); ++i) {
          EXPECT_EQ(p.two_d[i].x, plain.two_d[i].x) << i;
          EXPECT_EQ(p.two_d[i].y, plain.two_d[i].y) << i;
        }
      }
    }
  }
}

// The independent sampler draws exactly what it did before the Sobol' sampler was added: next_1d() is the top
// 24 bits of mix64(key xor dimension * constant), and begin_vertex leaves its counter alone.
TEST(SampleStream, IndependentLatticeValuesAreUnchanged) {
  const std::uint64_t seed = 42, pixel = 17, index = 5;
  const std::uint64_t key = mix64(mix64(mix64(seed) ^ pixel) ^ index);
  SampleStream s(seed, pixel, index);
  SampleStream t(seed, pixel, index, SamplerKind::independent_lattice);
  for (std::uint64_t d = 1; d <= 6; ++d) {
    const float expected = static_cast<float>(mix64(key ^ (0x632be59bd9b4e019ULL * d)) >> 40) * 0x1.0p-24f;
    t.begin_vertex(static_cast<int>(d));
    EXPECT_EQ(s.next_1d(), expected) << d;
    EXPECT_EQ(t.next_1d(), expected) << d;
  }
}

// Values are a function of (seed, pixel, index, set) alone.
TEST(SampleStream, SamplesAreCounterBased) {
  for (SamplerKind kind : {SamplerKind::owen_sobol, SamplerKind::independent_lattice}) {
    const PathSamples a = draw(SampleStream(8, 100, 33, kind), 4), b = draw(SampleStream(8, 100, 33, kind), 4);
    const PathSamples c = draw(SampleStream(9, 100, 33, kind), 4);
    EXPECT_EQ(a.pixel.x, b.pixel.x);
    EXPECT_EQ(a.wavelength, b.wavelength);
    EXPECT_EQ(a.one_d, b.one_d);
    for (std::size_t d = 0; d < a.two_d.size(); ++d) EXPECT_EQ(a.two_d[d].y, b.two_d[d].y);
    EXPECT_NE(a.wavelength, c.wavelength);
    for (const auto& p : a.two_d) EXPECT_TRUE(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f);
    for (float u : a.one_d) EXPECT_TRUE(u >= 0.0f && u < 1.0f);
  }
}

const char* kScene = R"({
    "camera": {"position": [0, 1, 3], "look_at": [0, 0.5, 0], "up": [0, 1, 0], "fov": 50},
    "materials": {"w": {"type": "lambert", "reflectance": 0.6}, "m": {"type": "mirror"}},
    "shapes": [{"type": "rectangle", "corner": [-2, 0, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "w"},
               {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "m"},
               {"type": "disk", "center": [0, 2, 0], "normal": [0, -1, 0], "radius": 0.3,
                "emission": {"spectrum": {"blackbody": 4000}, "luminance": 5000}}],
    "lights": [{"type": "point", "position": [1, 1.5, 1], "intensity": 50}]
  })";

std::vector<double> render_y(SamplerKind kind, int threads, int first_sample, int spp) {
  const SceneDescription d = parse_scene(kScene, "test.json");
  const auto scene = Scene::build(d);
  const Camera camera(d.camera->position, d.camera->look_at, d.camera->up, d.camera->fov_deg, 20, 20);
  Film film(20, 20);
  RenderSettingsResolved s;
  s.spp = spp;
  s.first_sample = first_sample;
  s.tracer.max_depth = 6;
  s.tracer.sampler = kind;
  s.seed = 3;
  s.threads = threads;
  render_image(*scene, camera, s, film, {});
  std::vector<double> y;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      double xyz[3];
      film.xyz(i, j, xyz);
      y.push_back(xyz[1]);
    }
  return y;
}

// Same bits on 1 and 2 threads for both samplers; the samplers differ; a share of the samples (a part's
// [first_sample, spp)) is the same whichever run renders it: two halves average to the whole run.
TEST(SampleStream, RendersAreDeterministicForBothSamplers) {
  for (SamplerKind kind : {SamplerKind::owen_sobol, SamplerKind::independent_lattice}) {
    const auto one = render_y(kind, 1, 0, 8), two = render_y(kind, 2, 0, 8);
    EXPECT_EQ(one, two) << to_string(kind);
    const auto first = render_y(kind, 2, 0, 4), second = render_y(kind, 1, 4, 8);
    for (std::size_t p = 0; p < one.size(); ++p)
      EXPECT_NEAR(0.5 * (first[p] + second[p]), one[p], 1e-5 * (1.0 + std::abs(one[p]))) << p;
  }
  EXPECT_NE(render_y(SamplerKind::owen_sobol, 2, 0, 8), render_y(SamplerKind::independent_lattice, 2, 0, 8));
}

TEST(SamplerKind, NamesRoundTripAndBadNamesFailNamingWhere) {
  EXPECT_EQ(parse_sampler_kind("owen-sobol", "x"), SamplerKind::owen_sobol);
  EXPECT_EQ(parse_sampler_kind(to_string(SamplerKind::independent_lattice), "x"), SamplerKind::independent_lattice);
  try {
    parse_sampler_kind("sobol", "scene.json: render.sampler");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scene.json: render.sampler"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("owen-sobol or independent-lattice"), std::string::npos);
  }
}

}  // namespace
}  // namespace candela
