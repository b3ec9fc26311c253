// Random numbers that depend only on what they are for, never on the order
// in which they are drawn: a counter-based generator.
//
// A sweep's random values must be the same whatever -j is and however the
// run list is sharded, so no generator state is carried from one run to the
// next: the u for (seed, sample, axis) is a hash of those three numbers
// (SplitMix64's finaliser, Steele, Lea and Flood 2014, applied in a chain).
// The hash is spelled out here, not taken from <random>, so that the values
// are the same with every standard library.
#pragma once

#include <cstdint>

namespace intgrl::sweep {

// SplitMix64's output function: a bijection of 64-bit words with good
// avalanche (every input bit changes every output bit with probability 1/2).
constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A word for the pair (key, counter).
constexpr std::uint64_t HashPair(std::uint64_t key, std::uint64_t counter) {
  return SplitMix64(key ^ SplitMix64(counter));
}

// A uniform number in the open interval (0, 1) from a word: its top 53 bits
// plus one half, so neither 0 nor 1 is ever returned (the inverse CDFs of
// normal and lognormal are infinite there).
constexpr double UnitOpen(std::uint64_t word) {
  return (static_cast<double>(word >> 11) + 0.5) * 0x1.0p-53;
}

// The uniform draw for sample `sample` of random axis `axis` under `seed`.
constexpr double SampleUniform(std::uint64_t seed, std::uint64_t sample, std::uint64_t axis) {
  return UnitOpen(HashPair(HashPair(seed, axis), sample));
}

}  // namespace intgrl::sweep
