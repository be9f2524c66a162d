#pragma once
// Per-trial random numbers that depend on (seed, point, trial) alone, so that a trial is
// bit-identical on any worker, thread or re-run of the same build. The generator and the
// normal transform are written out here rather than taken from <random>, whose
// distributions are implementation-defined and may differ between standard libraries.

#include <algorithm>
#include <array>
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

/// One step of xoshiro256++ (Blackman and Vigna 2019) on a word type: a 64-bit word, or an
/// xsimd batch of them (one generator per lane, LaneNormalStreams).
template <typename W>
W xoshiro_next(std::array<W, 4>& s) {
  const auto rotl = [](const W& x, int k) { return (x << k) | (x >> (64 - k)); };
  const W result = rotl(s[0] + s[3], 23) + s[0];
  const W t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

/// Uniform in (-1, 1) from 53 random bits, (n - 2^53) 2^-53 for n the top 54 bits of `bits`
/// (the lowest of them the sign's). n - 2^53 is an integer of at most 53 bits, so its double
/// is exact: converted from 64 bits where the instruction set has the conversion (AVX-512DQ),
/// else computed from two 27-bit halves as doubles; the same value either way.
template <typename V>
V symmetric_uniform(const lane_math_detail::BitsOf<V>& bits) {
  using lane_math_detail::small_integer_value;
  using Bits = lane_math_detail::BitsOf<V>;
  const Bits n = bits >> 10;
#ifdef __AVX512DQ__
  // The intrinsic, because xsimd's batches of doubles on its avx512dq architecture do not
  // compile in Debian's xsimd (its avx512cd architecture declares no register of doubles).
  if constexpr (lane_width<V> == 8) {
    const __m512i centred = _mm512_sub_epi64(n, _mm512_set1_epi64(std::int64_t{1} << 53));
    return V(_mm512_cvtepi64_pd(centred)) * 0x1p-53;
  }
#endif
  const V high = small_integer_value<V>(n >> 27);
  const V low = small_integer_value<V>(n & Bits(std::uint64_t{0x7ffffff}));
  return ((high * 0x1p27 - 0x1p53) + low) * 0x1p-53;
}

/// The xoshiro256++ state (Blackman and Vigna 2019) of the trial of `key`: the three key parts
/// chained through the mixer, so that neighbouring keys give unrelated states.
inline std::array<std::uint64_t, 4> generator_state(const TrialKey& key) {
  std::uint64_t mix = key.seed;
  mix = splitmix64(mix) ^ key.point;
  mix = splitmix64(mix) ^ key.trial;
  std::array<std::uint64_t, 4> state;
  for (auto& word : state) word = splitmix64(mix);
  return state;
}

/// The polar method's factor sqrt(-2 log s / s), for s in (0, 1), by the product's own log
/// (lane_math.hpp).
template <typename V>
V polar_factor(const V& s) {
  return lane_sqrt(-2.0 * lane_log_of_normal(s) / s);
}

/// Each trial's standard normal variates, one trial per lane of the lane type V (lanes.hpp; V =
/// double is one trial): xoshiro256++ seeded from the trial's key (generator_state) and
/// Marsaglia's polar method, which uses only +, *, /, sqrt and the product's own log
/// (lane_math.hpp), so that no run-time choice of the C library's changes a variate. All lanes'
/// generators are stepped at once; each lane draws until it has its own pairs, a lane that has
/// them (or is not wanted) keeps its state (docs/ARCHITECTURE.md, "Bit identity", rule 4).
template <typename V>
class LaneNormalStreams {
 public:
  using Bits = lane_math_detail::BitsOf<V>;
  static constexpr int width = lane_width<V>;

  /// Lane `lane` starts the noise of the trial of `key`.
  void start_lane(int lane, const TrialKey& key) {
    const std::array<std::uint64_t, 4> state = generator_state(key);
    for (std::size_t word = 0; word < 4; ++word) {
      std::array<std::uint64_t, width> values = words(state_[word]);
      values[static_cast<std::size_t>(lane)] = state[word];
      state_[word] = from_words(values);
    }
  }

  /// The next 2 N standard normal variates of each wanted lane (the N pairs' uniform points
  /// drawn first, in order, then their factors, which do not wait for one another); zero in the
  /// other lanes.
  ///
  /// Each lane needs N accepted points, so the first N rounds draw in every wanted lane
  /// without asking which lanes still need one; only the rounds after them, for the lanes
  /// whose points were rejected, keep the other lanes' generators where they are. A lane's
  /// accepted points are shifted into a register of N slots (the newest first), so that no
  /// round looks up which slot a lane fills; s = u^2 + v^2 is recomputed from the kept
  /// points, the same expression as the round's.
  template <std::size_t N>
  std::array<V, 2 * N> next_normals(const std::array<bool, width>& wanted) {
    const auto want = Lanes<V>::mask(wanted);
    const bool every_lane = lane_all(want);
    std::array<V, N> u, v;  // slot 0 the newest point
    u.fill(V(0.0));
    v.fill(V(0.0));
    V filled(0.0);
    // One round: every lane in `drawing` draws a point; the accepted ones are shifted in.
    // `slots_in_use` bounds the slots a round can reach (after t rounds, at most t are full).
    const auto round = [&](const auto& drawing, bool every_lane_draws, std::size_t slots_in_use) {
      std::array<Bits, 4> next = state_;
      const V cu = symmetric_uniform<V>(xoshiro_next(next));
      const V cv = symmetric_uniform<V>(xoshiro_next(next));
      if (every_lane_draws) {
        state_ = next;
      } else {
        for (std::size_t word = 0; word < 4; ++word)
          state_[word] = select_words(drawing, next[word], state_[word]);
      }
      const V cs = cu * cu + cv * cv;
      const auto accepted =
          drawing & (cs < 1.0) & (cs != 0.0);  // a point in the unit disc less its centre
      for (std::size_t j = std::min(slots_in_use, N - 1); j > 0; --j) {
        u[j] = lane_select(accepted, u[j - 1], u[j]);
        v[j] = lane_select(accepted, v[j - 1], v[j]);
      }
      u[0] = lane_select(accepted, cu, u[0]);
      v[0] = lane_select(accepted, cv, v[0]);
      filled = lane_select(accepted, filled + 1.0, filled);
    };
    for (std::size_t t = 0; t < N; ++t) round(want, every_lane, t);
    const V goal = lane_select(want, V(static_cast<double>(N)), V(0.0));
    for (auto drawing = filled < goal; lane_any(drawing); drawing = filled < goal)
      round(drawing, false, N);
    std::array<V, 2 * N> out;
    for (std::size_t j = 0; j < N; ++j) {
      const V& pu = u[N - 1 - j];
      const V& pv = v[N - 1 - j];
      // A lane that draws none has u = v = 0; its s is any valid one.
      const V factor = polar_factor(lane_select(want, pu * pu + pv * pv, V(0.5)));
      out[2 * j] = pu * factor;
      out[2 * j + 1] = pv * factor;
    }
    return out;
  }

 private:
  // The words of each lane, and back; a select of words by a mask of the doubles' lanes (a
  // blend of bits, whatever they would mean as doubles).
  static std::array<std::uint64_t, width> words(const Bits& b) {
    if constexpr (width == 1) {
      return {b};
    } else {
      std::array<std::uint64_t, width> out;
      b.store_unaligned(out.data());
      return out;
    }
  }
  static Bits from_words(const std::array<std::uint64_t, width>& w) {
    if constexpr (width == 1) {
      return w[0];
    } else {
      return Bits::load_unaligned(w.data());
    }
  }
  template <typename Mask>
  static Bits select_words(const Mask& take, const Bits& a, const Bits& b) {
    if constexpr (width == 1) {
      return take ? a : b;
    } else {
      using namespace lane_math_detail;
      return bits_of(lane_select(take, double_of(a), double_of(b)));
    }
  }

  std::array<Bits, 4> state_{};
};

}  // namespace bikeofc::core
