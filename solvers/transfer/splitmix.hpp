#pragma once
// Deterministic uniform numbers (splitmix64): the same sequence on every platform and standard
// library, unlike std::uniform_real_distribution, whose algorithm each library chooses. The
// transfer solver's random starts and detour stops draw from it, so a pair gets the same result
// from any build that shares a cache or an MPI run.
#include <cstdint>

namespace robotour {

struct SplitMix64 {
  std::uint64_t state;
  // Uniform in [−1, 1).
  double symmetric() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
  }
};

}  // namespace robotour
