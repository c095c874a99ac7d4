// lithe SDK: splitmix64 (Steele, Lea & Flood, OOPSLA 2014), the small generator lithe seeds and
// hashes with, so the same seed gives the same numbers on every platform and standard library.
#ifndef LITHE_SDK_RANDOM_H_
#define LITHE_SDK_RANDOM_H_

#include <cstdint>

namespace lithe {

// The increment of splitmix64's state (2^64 / golden ratio).
inline constexpr uint64_t kSplitmix64Gamma = 0x9E3779B97F4A7C15ull;

// splitmix64's output for the state before `x`: a well mixed function of x (also a hash step).
inline uint64_t splitmix64(uint64_t x) {
  x += kSplitmix64Gamma;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The generator: the next number of the sequence whose state is `state`, which it advances.
inline uint64_t splitmix64_next(uint64_t& state) {
  const uint64_t z = splitmix64(state);
  state += kSplitmix64Gamma;
  return z;
}

}  // namespace lithe

#endif  // LITHE_SDK_RANDOM_H_
