#pragma once
// Seeded random numbers that give the same values on every platform (the standard
// distributions are implementation-defined, so they are not used for anything written to disk).

#include <cstdint>
#include <random>
#include <vector>

namespace mjnav {

using Rng = std::mt19937_64;

/// Uniform in [0, 1) with 53 random bits.
inline double Uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform in [lo, hi).
inline double Uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * Uniform01(rng); }

/// Uniform integer in [0, n); n must be positive.
inline int UniformInt(Rng& rng, int n) {
  return static_cast<int>((static_cast<unsigned __int128>(rng()) * static_cast<uint64_t>(n)) >> 64);
}

/// Uniform integer in [lo, hi] (both inclusive).
inline int UniformIntInclusive(Rng& rng, int lo, int hi) { return lo + UniformInt(rng, hi - lo + 1); }

/// Fisher-Yates shuffle driven by UniformInt.
template <typename T>
void Shuffle(std::vector<T>& items, Rng& rng) {
  for (int i = static_cast<int>(items.size()) - 1; i > 0; --i) {
    std::swap(items[i], items[UniformInt(rng, i + 1)]);
  }
}

/// A child generator for a named sub-task, so adding draws in one stage does not shift another.
inline Rng ChildRng(uint64_t seed, uint64_t stream) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                    static_cast<uint32_t>(stream), static_cast<uint32_t>(stream >> 32)};
  return Rng(seq);
}

}  // namespace mjnav
