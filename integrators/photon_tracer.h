#pragma once
// The first pass of photon mapping: photons leave the lights in proportion to
// their radiant power (Scene::emission_sampler, whatever the next-event
// selection is), each carrying flux_weight / (P(light) N) in W/nm at the
// pass's wavelengths, and are traced with the BSDFs' importance (adjoint)
// sampling. At each scattering event Russian roulette follows the lecture's
// rule for several channels: the photon goes on with probability
// P = max_i(beta_i w_i) / max_i(beta_i) (w the event's weight f |cos| / p per
// wavelength, at most 1) and survivors carry beta w / P, so a photon's power
// stays near its emitted power. Nothing is stored at specular (delta) events.
//
//  * global map: every hit on a non-specular surface (direct hits included):
//    the radiance estimate there is all the light reflected at that point;
//  * caustic map: hits on a non-specular surface after a chain of one or
//    more specular events straight from the light (L S+ D), and nothing after.
//
// A dispersive event keeps only the hero wavelength (its power then stands
// for all four samples, see Photon::hero_only). Deterministic: photon i of a
// map depends only on the seed, the pass, the map and i.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "integrators/photon.h"
#include "scenes/scene.h"
#include "spectral/sampled_wavelengths.h"

namespace candela {

//  * shadow map (the lecture's shadow photons, optional): where each photon's
//    straight line from its light first meets a non-specular surface an
//    illumination photon, at every later surface along the same line a shadow
//    photon; their power slots carry no power but the light's index in
//    Scene::lights() (slot 0) and 1 or 0 for lit or shadowed (slot 1). Next-event
//    estimation may skip its shadow ray where the nearby photons of the light
//    agree (integrators/shadow_photon_hint.h).
//  * indirect (progressive photon mapping): every hit on a non-specular surface
//    after at least one scattering event, that is all light but the direct,
//    which next-event estimation takes.
enum class PhotonMapKind : std::uint8_t { global, caustic, shadow, indirect };

struct PhotonTraceStats {
  std::uint64_t emitted = 0;  // the N every stored power is divided by
  std::uint64_t stored = 0;
  std::uint64_t rays = 0;
};

// Traces `count` photons for one map at the wavelengths lambda (in parallel,
// in a deterministic order). max_depth bounds the scattering events.
std::vector<Photon> trace_photons(const Scene& scene, PhotonMapKind kind, std::uint64_t count, int max_depth,
                                  const SampledWavelengths& lambda, std::uint64_t seed, std::uint64_t pass,
                                  PhotonTraceStats& stats);

// The memory a map traced by trace_photons from `emitted` photons is expected to need at its peak, for the memory
// check before a job: one stored photon per emitted photon (a diffuse scene stores about one per bounce, so more; a
// caustic map far fewer), held twice while the blocks are concatenated: 2 x sizeof(Photon) (32 B) per photon.
inline std::uint64_t photon_map_bytes(std::uint64_t emitted) { return 2 * emitted * sizeof(Photon); }

// The same photons, handed to consume block by block (block b: the photons
// stored by emitted photons b * kPhotonBlock up to (b + 1) * kPhotonBlock, in
// emission order) from the tracing threads, in any order of blocks, instead of
// being kept: the caller decides what to keep.
inline constexpr std::uint64_t kPhotonBlock = 4096;
void for_each_photon_block(const Scene& scene, PhotonMapKind kind, std::uint64_t count, int max_depth,
                           const SampledWavelengths& lambda, std::uint64_t seed, std::uint64_t pass,
                           const std::function<void(std::uint64_t, std::span<const Photon>)>& consume,
                           PhotonTraceStats& stats);

}  // namespace candela
