#pragma once
#include <cstdint>

namespace gondola {

// splitmix64's finaliser: spreads the bits of x, the same on every machine. For pseudo-random
// choices that must repeat exactly (stall offsets, link jitter), never for security.
inline uint64_t hash_mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace gondola
