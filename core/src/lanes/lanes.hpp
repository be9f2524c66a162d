#pragma once
// The lane types of the trial (batched_trial_kernel.hpp): `double` (one lane: one trial) or an
// xsimd batch of doubles (the width of the build's instruction set), which give the same bits
// per lane by the rules of docs/ARCHITECTURE.md, "Bit identity".

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <xsimd/xsimd.hpp>

namespace bikeofc::core {

template <typename V>
struct Lanes;

template <>
struct Lanes<double> {
  static constexpr int width = 1;
  using Array = std::array<double, 1>;
  using Mask = bool;
  static Array to_array(double v) { return {v}; }
  static Mask mask(const std::array<bool, 1>& take) { return take[0]; }
  static std::array<bool, 1> bools(Mask m) { return {m}; }
  static double from_array(const Array& a) { return a[0]; }
};

template <typename Arch>
struct Lanes<xsimd::batch<double, Arch>> {
  using V = xsimd::batch<double, Arch>;
  static constexpr int width = static_cast<int>(V::size);
  using Array = std::array<double, V::size>;
  using Mask = xsimd::batch_bool<double, Arch>;
  static Mask mask(const std::array<bool, V::size>& take) {
    return Mask::load_unaligned(take.data());
  }
  /// The inverse of mask().
  static std::array<bool, V::size> bools(const Mask& m) {
    std::array<bool, V::size> out;
    m.store_unaligned(out.data());
    return out;
  }
  static Array to_array(const V& v) {
    Array a;
    v.store_unaligned(a.data());
    return a;
  }
  static V from_array(const Array& a) { return V::load_unaligned(a.data()); }
};

template <typename V>
inline constexpr int lane_width = Lanes<V>::width;

/// The batch of doubles of this build's instruction set (2 lanes with SSE2).
using NativeBatch = xsimd::batch<double>;

// Elementwise operations that read the same on both lane types. Each is the IEEE operation
// per lane (abs, max, sqrt are exact or correctly rounded), so lanes agree with doubles.
inline double lane_abs(double v) { return std::abs(v); }
inline double lane_max(double a, double b) { return std::max(a, b); }
inline double lane_sqrt(double v) { return std::sqrt(v); }
template <typename A>
xsimd::batch<double, A> lane_abs(const xsimd::batch<double, A>& v) {
  return xsimd::abs(v);
}
template <typename A>
xsimd::batch<double, A> lane_max(const xsimd::batch<double, A>& a,
                                 const xsimd::batch<double, A>& b) {
  return xsimd::max(a, b);
}
template <typename A>
xsimd::batch<double, A> lane_sqrt(const xsimd::batch<double, A>& v) {
  return xsimd::sqrt(v);
}

/// a where `take`, else b (take: a bool, or a batch of them from a comparison of batches).
inline double lane_select(bool take, double a, double b) { return take ? a : b; }
template <typename A>
xsimd::batch<double, A> lane_select(const xsimd::batch_bool<double, A>& take,
                                    const xsimd::batch<double, A>& a,
                                    const xsimd::batch<double, A>& b) {
  return xsimd::select(take, a, b);
}
/// Whether any lane of a comparison is true.
inline bool lane_any(bool v) { return v; }
template <typename A>
bool lane_any(const xsimd::batch_bool<double, A>& v) {
  return xsimd::any(v);
}
/// Whether every lane of a comparison is true.
inline bool lane_all(bool v) { return v; }
template <typename A>
bool lane_all(const xsimd::batch_bool<double, A>& v) {
  return xsimd::all(v);
}

/// Whether T is a lane type (double or a batch of doubles), as opposed to, say, Eigen's
/// AutoDiffScalar, which the model's templates also take.
template <typename T>
inline constexpr bool is_lane_type = false;
template <>
inline constexpr bool is_lane_type<double> = true;
template <typename A>
inline constexpr bool is_lane_type<xsimd::batch<double, A>> = true;

}  // namespace bikeofc::core
