// An episode's random choices: splitmix64 from the episode's seed, the same with every standard library.
#pragma once

#include <cstdint>

namespace weft::harness {

// The next number of the sequence at `state` (advanced).
inline std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1), from the next number's top 53 bits.
inline double uniform_random(std::uint64_t& state) { return static_cast<double>(next_random(state) >> 11) * 0x1.0p-53; }

}  // namespace weft::harness
