#pragma once

#include <cstdint>

namespace sightline::fractals {

// Counter-based randomness: every random value is a pure function of (seed,
// counters), so results do not depend on the order of evaluation, the number of
// threads, the machine or the compiler. The standard library's distributions
// are implementation-defined and are never used for generated geometry.

// SplitMix64's finalizer (Steele, Lea and Flood 2014): a bijective mix of 64 bits.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// 64 random bits for the counters (a, b, c) under `seed`.
constexpr std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                                     std::uint64_t c = 0) {
  std::uint64_t h = mix64(seed + 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ (a + 0x632be59bd9b4e019ULL));
  h = mix64(h ^ (b + 0x8cb92ba72f3d8dd7ULL));
  return mix64(h ^ (c + 0xd6e8feb86659fd93ULL));
}

// A uniform double in [0, 1) from the top 53 bits.
constexpr double unit_interval(std::uint64_t bits) {
  return double(bits >> 11) * 0x1.0p-53;
}

// A zero-mean, unit-variance, bell-shaped value from 64 bits: the Irwin-Hall
// sum of four uniforms (16 bits each), centred and scaled. It needs only
// exact additions and one multiplication, so it is bit-identical everywhere
// (a Box-Muller Gaussian would depend on the math library's log and cos).
constexpr double bell(std::uint64_t bits) {
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += (double((bits >> (16 * k)) & 0xffffu) + 0.5) * 0x1.0p-16;
  return (sum - 2.0) * 1.7320508075688772;  // sqrt(3): Var of the sum is 4/12
}

}  // namespace sightline::fractals
