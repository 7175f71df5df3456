#pragma once
// Photon: one stored hit of the photon tracing pass, 32 bytes.
//
// Two unit vectors share one 32-bit word with the kd-tree's split axis: each
// is octahedrally mapped to the square [-1,1]^2 (the upper hemisphere onto the
// inner diamond, the lower one folded over the corners) and quantised to a
// 181 x 181 grid, 15 bits (181^2 = 32761 <= 2^15). An odd grid has points on
// the centre, the corners and along the diamond's edges and the border, so the
// six axis directions are exact and no direction next to a seam (the equator,
// the folds of the lower half) has to jump across it. The encoder tries the four
// surrounding grid points and keeps the one nearest in angle. The round trip
// is off by at most kOctahedral15MaxError = 0.016 radians (0.92 degrees; the
// largest seen in 6e7 random directions is 0.0157, at the centres of the
// octahedron's faces, where the grid is coarsest on the sphere), checked by
// the tests. Enough for diffuse or broad glossy lobes. The surface normal,
// used only by the normal test of the radiance estimate, gets a 127 x 127
// grid, 14 bits, off by at most kOctahedral14MaxError = 0.023 radians.
//
// The word: bits 0-14 the direction the photon came from, 15-28 the surface
// normal, bit 29 hero_only, 30-31 the split axis (0, 1, 2; 3 on the tree's leaves).

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/vec3.hpp>

#include "spectral/sampled_spectrum.h"

namespace candela {

inline constexpr int kOctahedral15Levels = 181;         // grid points per side
inline constexpr float kOctahedral15MaxError = 0.016f;  // radians, round trip
inline constexpr int kOctahedral14Levels = 127;
inline constexpr float kOctahedral14MaxError = 0.023f;

// A non-zero vector (it need not be unit) to its octahedral code on a grid of Levels points per side (odd).
template <int Levels>
std::uint32_t encode_octahedral(const glm::vec3& v);

// The unit vector a code stands for (codes >= Levels^2 are invalid).
template <int Levels>
inline glm::vec3 decode_octahedral(std::uint32_t code) {
  constexpr float kStep = 2.0f / static_cast<float>(Levels - 1);
  const float u = static_cast<float>(code / Levels) * kStep - 1.0f;
  const float v = static_cast<float>(code % Levels) * kStep - 1.0f;
  glm::vec3 d(u, v, 1.0f - std::abs(u) - std::abs(v));
  if (d.z < 0.0f) {  // the lower hemisphere, unfolded
    d.x = std::copysign(1.0f - std::abs(v), u);
    d.y = std::copysign(1.0f - std::abs(u), v);
  }
  return d * (1.0f / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
}

inline std::uint32_t encode_octahedral15(const glm::vec3& v) { return encode_octahedral<kOctahedral15Levels>(v); }
inline glm::vec3 decode_octahedral15(std::uint32_t code) { return decode_octahedral<kOctahedral15Levels>(code); }
inline std::uint32_t encode_octahedral14(const glm::vec3& v) { return encode_octahedral<kOctahedral14Levels>(v); }
inline glm::vec3 decode_octahedral14(std::uint32_t code) { return decode_octahedral<kOctahedral14Levels>(code); }

struct Photon {
  static_assert(kSpectrumSamples == 4, "Photon's layout assumes 4 wavelengths");

  glm::vec3 position{0.0f};
  std::array<float, kSpectrumSamples> power{};  // W/nm at the pass's hero wavelengths
  std::uint32_t packed = 0;                     // directions and split axis, as above

  SampledSpectrum power_spectrum() const { return SampledSpectrum(power); }
  void set_power(const SampledSpectrum& s) { power = s.values(); }

  // Unit vector from the hit toward where the photon came from.
  glm::vec3 incoming() const { return decode_octahedral15(packed & kCodeMask); }
  // Unit surface normal at the hit.
  glm::vec3 normal() const { return decode_octahedral14((packed >> 15) & kNormalMask); }
  // Both directions at once (non-zero, need not be unit); keeps the split axis and the flag.
  void set_directions(const glm::vec3& incoming, const glm::vec3& normal) {
    packed = (packed & ~kDirectionsMask) | encode_octahedral15(incoming) | (encode_octahedral14(normal) << 15);
  }
  // The photon passed a dispersive event and kept only its hero wavelength: power[0] then stands for all
  // four samples (it carries the factor 4 of SampledWavelengths::terminate_secondary) and the others are 0.
  bool hero_only() const { return (packed & kHeroOnlyBit) != 0; }
  void set_hero_only(bool on) { packed = on ? (packed | kHeroOnlyBit) : (packed & ~kHeroOnlyBit); }

  int split_axis() const { return static_cast<int>(packed >> 30); }
  void set_split_axis(int axis) { packed = (packed & ~kAxisMask) | (static_cast<std::uint32_t>(axis) << 30); }

 private:
  static constexpr std::uint32_t kCodeMask = (1u << 15) - 1u;
  static constexpr std::uint32_t kNormalMask = (1u << 14) - 1u;
  static constexpr std::uint32_t kDirectionsMask = (1u << 29) - 1u;
  static constexpr std::uint32_t kHeroOnlyBit = 1u << 29;
  static constexpr std::uint32_t kAxisMask = 3u << 30;
};
static_assert(sizeof(Photon) <= 32);

inline Photon make_photon(const glm::vec3& position, const glm::vec3& incoming, const glm::vec3& normal,
                          const SampledSpectrum& power, bool hero_only = false) {
  Photon p;
  p.position = position;
  p.set_power(power);
  p.set_directions(incoming, normal);
  p.set_hero_only(hero_only);
  return p;
}

}  // namespace candela
