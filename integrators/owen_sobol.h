#pragma once
// Owen-scrambled Sobol' points of two dimensions, by hashing (Burley 2020,
// "Practical Hash-based Owen Scrambling", JCGT 9(4)).
//
// The first two dimensions of the Sobol' sequence need no table of direction
// numbers: dimension 0 is the van der Corput sequence (the index's bits
// mirrored about the binary point) and dimension 1 has the upper-triangular
// Pascal matrix mod 2 as its generator matrix (primitive polynomial x + 1,
// m_i = 1). Together they form a (0, 2)-sequence in base 2: every aligned
// block of 2^k consecutive indices is a (0, k, 2)-net, with exactly one point
// in each 2^a x 2^b elementary box (a + b = k).
//
// Owen's nested uniform scrambling keeps that property and randomises the
// points. It is computed here with a hash in which bit b of the output depends
// only on bits 0..b of the input (the Laine-Karras permutation with the
// constants Burley published), applied to the bit-reversed value, so that
// each binary digit of the result depends only on the digits before it: a
// random permutation of every dyadic interval's two halves, independent per
// interval. The same scramble applied to the bit-reversed sample index
// shuffles the order of the points (Burley, section 4): indices [0, 2^k) go
// to an aligned block of 2^k indices of the sequence, in a random order.
//
// Every function here works in 32-bit fixed point: a value v stands for
// v / 2^32 in [0, 1).

#include <cstdint>

namespace candela::owen {

// The 32 bits of x in reverse order.
inline std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  return __builtin_bswap32(x);
}

// Both halves of x bit-reversed at once: reverse_bits of the low half in
// the high half and of the high half in the low half (the 64-bit reversal).
inline std::uint64_t reverse_bits_pair(std::uint64_t x) {
  x = ((x >> 1) & 0x5555555555555555ull) | ((x & 0x5555555555555555ull) << 1);
  x = ((x >> 2) & 0x3333333333333333ull) | ((x & 0x3333333333333333ull) << 2);
  x = ((x >> 4) & 0x0f0f0f0f0f0f0f0full) | ((x & 0x0f0f0f0f0f0f0f0full) << 4);
  return __builtin_bswap64(x);
}

// A bijection of 32-bit integers in which output bit b depends only on input
// bits 0..b: each step (adding the seed, xor with a multiple by an even
// constant) is invertible and carries information only towards higher bits.
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Owen's nested uniform scramble of the fixed-point value x (digit 1 is the
// most significant bit).
inline std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// The same scramble of a value given bit-reversed (digit 1 in bit 0), which
// saves the first reversal where the value is computed reversed anyway.
inline std::uint32_t nested_uniform_scramble_reversed(std::uint32_t reversed, std::uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reversed, seed));
}

// Dimension 1 of the Sobol' sequence for index i, bit-reversed (digit d, counted
// from 0 at the most significant, in bit d). Its generator matrix is
// C[d][k] = binomial(k, d) mod 2 (k: the index bit), which by
// Lucas' theorem is 1 exactly when the bits of d are a subset of those of k;
// so digit d is the xor of the index bits k that are supersets of d: the
// superset transform over GF(2), in five shift-and-mask steps.
inline std::uint32_t sobol_dimension1_reversed(std::uint32_t i) {
  i ^= (i >> 1) & 0x55555555u;
  i ^= (i >> 2) & 0x33333333u;
  i ^= (i >> 4) & 0x0f0f0f0fu;
  i ^= (i >> 8) & 0x00ff00ffu;
  i ^= (i >> 16) & 0x0000ffffu;
  return i;
}

// Dimension 0 (van der Corput) and dimension 1 of the Sobol' sequence, unscrambled.
inline std::uint32_t sobol_dimension0(std::uint32_t i) { return reverse_bits(i); }
inline std::uint32_t sobol_dimension1(std::uint32_t i) { return reverse_bits(sobol_dimension1_reversed(i)); }

// The shuffled index of sample n: a random permutation of each aligned block
// of 2^k indices, for every k (Burley, section 4).
inline std::uint32_t shuffle_index(std::uint32_t n, std::uint32_t seed) { return nested_uniform_scramble(n, seed); }

struct Point2 {
  std::uint32_t x, y;
};

// Point n of an Owen-scrambled, shuffled 2-D Sobol' sequence, given n
// bit-reversed (a sample's n is the same for all its sets, so its reversal is
// computed once); the three seeds (shuffle, x scramble, y scramble) pick one
// independent randomisation.
inline Point2 scrambled_sobol_2d_reversed_index(std::uint32_t n_reversed, std::uint32_t shuffle_seed,
                                                std::uint32_t x_seed, std::uint32_t y_seed) {
  const std::uint32_t i = reverse_bits(laine_karras_permutation(n_reversed, shuffle_seed));  // shuffle_index(n)
  // Dimension 0 bit-reversed is the index itself. The two final reversals of
  // nested_uniform_scramble_reversed are done as one 64-bit reversal.
  const std::uint64_t x = laine_karras_permutation(i, x_seed);
  const std::uint64_t y = laine_karras_permutation(sobol_dimension1_reversed(i), y_seed);
  const std::uint64_t r = reverse_bits_pair((y << 32) | x);
  return {static_cast<std::uint32_t>(r >> 32), static_cast<std::uint32_t>(r)};
}
inline Point2 scrambled_sobol_2d(std::uint32_t n, std::uint32_t shuffle_seed, std::uint32_t x_seed,
                                 std::uint32_t y_seed) {
  return scrambled_sobol_2d_reversed_index(reverse_bits(n), shuffle_seed, x_seed, y_seed);
}

// Point n of an Owen-scrambled, shuffled van der Corput sequence (n given bit-reversed, or not).
inline std::uint32_t scrambled_sobol_1d_reversed_index(std::uint32_t n_reversed, std::uint32_t shuffle_seed,
                                                       std::uint32_t seed) {
  return nested_uniform_scramble_reversed(reverse_bits(laine_karras_permutation(n_reversed, shuffle_seed)), seed);
}
inline std::uint32_t scrambled_sobol_1d(std::uint32_t n, std::uint32_t shuffle_seed, std::uint32_t seed) {
  return scrambled_sobol_1d_reversed_index(reverse_bits(n), shuffle_seed, seed);
}

// The top 24 bits of a fixed-point value as a float in [0, 1) (exact).
inline float to_unit_float(std::uint32_t v) { return static_cast<float>(v >> 8) * 0x1.0p-24f; }

}  // namespace candela::owen
