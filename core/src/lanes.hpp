#pragma once
// The lane types of the batched trial (batched_trial.cpp): `double` (one lane) or an xsimd
// batch of doubles (the width of the build's instruction set). Per lane, +, -, *, / and sqrt
// of a batch are the IEEE operations on a double, so a lane computes what the scalar code
// computes as long as the order of the operations is the same and no multiply-add is
// contracted (-ffp-contract=off, cmake/CompilerFlags.cmake). Everything else (sin, cos, pow,
// the noise, the step-size control) is done per lane by the scalar code itself.

#include <array>
#include <cstddef>
#include <xsimd/xsimd.hpp>

namespace bikeofc::core {

template <typename V>
struct Lanes;

template <>
struct Lanes<double> {
  static constexpr int width = 1;
  using Array = std::array<double, 1>;
  static Array to_array(double v) { return {v}; }
  static double from_array(const Array& a) { return a[0]; }
};

template <typename Arch>
struct Lanes<xsimd::batch<double, Arch>> {
  using V = xsimd::batch<double, Arch>;
  static constexpr int width = static_cast<int>(V::size);
  using Array = std::array<double, V::size>;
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

/// a in the lanes where `take` is true, b in the others.
template <typename V>
V select_lanes(const std::array<bool, Lanes<V>::width>& take, const V& a, const V& b) {
  auto out = Lanes<V>::to_array(b);
  const auto from = Lanes<V>::to_array(a);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (take[i]) out[i] = from[i];
  return Lanes<V>::from_array(out);
}

}  // namespace bikeofc::core
