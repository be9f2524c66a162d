#pragma once
// The stability kind's computation ("kind": "stability"): the linear stability analysis of
// each point's delayed closed loop (core::point_stability). An analysis is not a trial: a
// stability experiment has no trial count, and its progress counts points analysed.

#include <string_view>

namespace bikeofc::spec {

/// One linear stability analysis of each point.
struct StabilityComputation {
  /// As specs ("kind") and the store (experiments.kind) spell the kind.
  static constexpr std::string_view kName = "stability";
  bool operator==(const StabilityComputation&) const = default;
};

}  // namespace bikeofc::spec
