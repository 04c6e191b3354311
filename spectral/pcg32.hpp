#pragma once
// PCG32 (pcg32_random_r, XSH RR 64/32; M. E. O'Neill, "PCG: A family of simple fast
// space-efficient statistically good algorithms for random number generation", HMC-CS-2014-0905,
// and the reference pcg_basic.c): a 16-byte generator cheap enough to seed per spectrum, with
// the same sequence on every platform (unlike std::uniform_real_distribution).

#include <cstdint>

namespace specshade {

class Pcg32 {
 public:
  using result_type = std::uint32_t;

  // pcg32_srandom_r(seed, stream): distinct streams give independent sequences.
  explicit Pcg32(std::uint64_t seed = 0x853c49e6748fea9bULL, std::uint64_t stream = 0xda3e39cb94b95bdbULL) {
    state_ = 0u;
    increment_ = (stream << 1u) | 1u;
    (*this)();
    state_ += seed;
    (*this)();
  }

  static constexpr result_type min() { return 0u; }
  static constexpr result_type max() { return 0xffffffffu; }

  result_type operator()() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, 1) with 53 random bits (two draws).
  double uniform() {
    const std::uint64_t high = (*this)(), low = (*this)();
    return static_cast<double>(((high << 32u) | low) >> 11u) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
  std::uint64_t increment_;
};

}  // namespace specshade
