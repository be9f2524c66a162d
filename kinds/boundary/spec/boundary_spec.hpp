#pragma once
// The boundary kind's computation ("kind": "boundary", docs/ADAPTIVE.md): it analyses points as
// a stability experiment does, but only those its trace of the stable region's boundary asks
// for, level by level.

#include <cstdint>
#include <string>
#include <string_view>

#include "bikeofc/analysis/boundary_tracing.hpp"

namespace bikeofc::spec {

/// Boundary tracing in a plane (the spec's "boundary" object, docs/ADAPTIVE.md): its two
/// parameters are the sweep's last two axes, x then y (fastest), each the finest lattice of
/// the trace (analysis::boundary_lattice_points), so every lattice point is a sweep point and
/// its analysis an ordinary stability row; every point of the other axes (a grid point) has
/// its own boundary. Only the points the trace asks for are analysed.
struct BoundaryComputation {
  /// As specs ("kind") and the store (experiments.kind) spell the kind.
  static constexpr std::string_view kName = "boundary";
  std::string x, y;  // numeric point parameters
  analysis::PlaneRange x_range, y_range;
  analysis::BoundaryTracingSettings settings;
  bool operator==(const BoundaryComputation& other) const {
    return x == other.x && y == other.y && x_range.low == other.x_range.low &&
           x_range.high == other.x_range.high && y_range.low == other.y_range.low &&
           y_range.high == other.y_range.high &&
           settings.coarse_points == other.settings.coarse_points &&
           settings.levels == other.settings.levels;
  }
  /// Sweep points per grid point: the lattice's points, squared.
  std::int64_t plane_points() const {
    const std::int64_t n = analysis::boundary_lattice_points(settings);
    return n * n;
  }
};

}  // namespace bikeofc::spec
