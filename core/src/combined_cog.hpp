#pragma once
// The lean angle of the combined centre of gravity of the lower and upper body, the
// quantity that [M] balances and reports (MODEL.md section 1).

#include <cmath>
#include <type_traits>

#include "lanes/lane_math.hpp"

namespace bikeofc::core {

struct CombinedCog {
  double m1;  // lower body mass [kg]
  double l1;  // its CoG height above the ground [m]
  double L1;  // hip height [m]
  double m2;  // upper body mass [kg]
  double l2;  // its CoG distance above the hip [m]

  /// theta_c = atan2(m1 l1 sin phi1 + m2 (L1 sin phi1 + l2 sin phi2), same with cos), on
  /// both lane types (lanes.hpp), by the product's own functions (lane_math.hpp).
  template <typename V>
  V lean(const V& phi1, const std::type_identity_t<V>& phi2) const {
    const LaneSinCos<V> lower = lane_sincos(phi1);
    const LaneSinCos<V> upper = lane_sincos(phi2);
    return lean(lower.sin, lower.cos, upper.sin, upper.cos);
  }
  /// The same from the sines and cosines of phi1 and phi2.
  template <typename V>
  V lean(const V& sin1, const std::type_identity_t<V>& cos1, const std::type_identity_t<V>& sin2,
         const std::type_identity_t<V>& cos2) const {
    const V horizontal = m1 * l1 * sin1 + m2 * (L1 * sin1 + l2 * sin2);
    const V vertical = m1 * l1 * cos1 + m2 * (L1 * cos1 + l2 * cos2);
    return lane_atan2(horizontal, vertical);
  }
  /// d theta_c / d phi1 at upright (0.821 for the SDP); the phi2 weight is 1 minus it.
  double linear_weight_lower() const { return (m1 * l1 + m2 * L1) / (m1 * l1 + m2 * (L1 + l2)); }
};

}  // namespace bikeofc::core
