#pragma once
// Per-trial random numbers that depend on (seed, point, trial) alone, so that a trial is
// bit-identical on any worker, thread or re-run of the same build. The generator and the
// normal transform are written out here rather than taken from <random>, whose
// distributions are implementation-defined and may differ between standard libraries.

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bikeofc/core/trial_result.hpp"
#include "lane_math.hpp"

namespace bikeofc::core {

/// SplitMix64 (Steele, Lea, Flood 2014): a bijective 64-bit mixer, used to derive
/// well-separated generator states from the trial key.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// xoshiro256++ (Blackman and Vigna 2019) seeded from the trial key, with standard normal
/// variates by Marsaglia's polar method (uses only +, *, /, sqrt and the product's own log,
/// lane_math.hpp, so that no run-time choice of the C library's changes a variate).
class NormalStream {
 public:
  explicit NormalStream(const TrialKey& key) {
    // Chain the three key parts through the mixer so that neighbouring keys give
    // unrelated states.
    std::uint64_t mix = key.seed;
    mix = splitmix64(mix) ^ key.point;
    mix = splitmix64(mix) ^ key.trial;
    for (auto& word : state_) word = splitmix64(mix);
  }

  std::uint64_t next_bits() {
    const std::uint64_t result = rotl(state_[0] + state_[3], 23) + state_[0];
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in (-1, 1), 53 random bits.
  double next_symmetric_uniform() {
    return static_cast<double>(static_cast<std::int64_t>(next_bits() >> 10) -
                               (std::int64_t{1} << 53)) *
           0x1.0p-53;
  }

  /// The uniform points (u, v) of N pairs of normal variates, and their s = u^2 + v^2: the
  /// variates are u f(s) and v f(s), f = polar_factor. For the batched trial, which takes
  /// the factors of all its lanes at once.
  template <std::size_t N>
  struct PolarPairs {
    std::array<double, N> u, v, s;
  };

  /// The next N pairs' points, as next_normals<2 N> draws them.
  /// @pre no spare variate is pending (next_normal() was called an even number of times).
  template <std::size_t N>
  PolarPairs<N> next_pairs() {
    assert(!has_spare_);
    PolarPairs<N> pairs;
    for (std::size_t i = 0; i < N; ++i) draw_pair(pairs.u[i], pairs.v[i], pairs.s[i]);
    return pairs;
  }

  /// The polar method's factor sqrt(-2 log s / s), for s in (0, 1), in lanes (lane_math.hpp):
  /// each lane the double's value bit for bit.
  template <typename V>
  static V polar_factor(const V& s) {
    return lane_sqrt(-2.0 * lane_log_of_normal(s) / s);
  }

  /// The next N (even) standard normal variates, the same values as N calls of next_normal():
  /// the pairs' uniforms are drawn first, in the same order, then their factors, which no
  /// longer wait for one another (a trial interval's eight variates: four independent
  /// logarithms instead of a chain of them).
  template <std::size_t N>
  std::array<double, N> next_normals() {
    static_assert(N % 2 == 0, "normals come in pairs");
    std::array<double, N> out;
    if (has_spare_) {
      for (double& n : out) n = next_normal();
      return out;
    }
    const PolarPairs<N / 2> pairs = next_pairs<N / 2>();
    for (std::size_t i = 0; i < N / 2; ++i) {
      const double factor = polar_factor(pairs.s[i]);
      out[2 * i] = pairs.u[i] * factor;
      out[2 * i + 1] = pairs.v[i] * factor;
    }
    return out;
  }

  /// A standard normal variate.
  double next_normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    draw_pair(u, v, s);
    const double factor = polar_factor(s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }

 private:
  // A point (u, v) uniform in the unit disc less its centre, s = u^2 + v^2.
  void draw_pair(double& u, double& v, double& s) {
    do {
      u = next_symmetric_uniform();
      v = next_symmetric_uniform();
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
  }

  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace bikeofc::core
