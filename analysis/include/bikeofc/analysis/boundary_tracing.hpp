#pragma once
// The boundary of a stable region in a plane of two parameters, traced to a resolution with
// far fewer evaluations than a grid of that resolution (issue 15 item 3, docs/ADAPTIVE.md).
//
// The rate f(x, y) (a spectral abscissa: < 0 stable) is evaluated on a coarse grid; every
// cell whose corners disagree in stability, and the four cells that share an edge with it, is
// split in four, and so on for `levels` levels, so that the samples end on the lattice of a full
// grid of (coarse - 1) * 2^levels + 1 points per axis but only near the boundary. At the finest
// level the boundary crosses the edges of the mixed cells where f changes sign (linearly
// interpolated), and the crossings chain into polylines (marching squares).
//
// What it can miss: a region (or a hole) that lies wholly inside one coarse cell, touching
// none of its corners. The coarse spacing is the size of the smallest region it finds for
// sure; the refinement of the neighbours catches a boundary that dips into a cell through an
// edge and leaves by the same edge.

#include <array>
#include <compare>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace bikeofc::analysis {

struct PlaneRange {
  double low = 0.0;
  double high = 1.0;
};

struct BoundaryTracingSettings {
  int coarse_points = 11;  // per axis, >= 2
  int levels = 3;          // halvings of the coarse spacing, >= 0
};

struct PlaneSample {
  double x = 0.0, y = 0.0;
  double rate = 0.0;  // f(x, y); NaN counts as unstable
  bool stable = false;
};

struct TracedBoundary {
  /// The boundary as polylines of (x, y): closed ones repeat their first point at the end;
  /// open ones end on the rectangle's edge.
  std::vector<std::vector<std::array<double, 2>>> polylines;
  std::vector<PlaneSample> samples;  // every evaluation, in the order made
  int lattice_points = 0;            // per axis of the finest lattice: the grid it stands for
  /// Whether the point (i, j) of the finest lattice is stable by the trace: its own sample
  /// where it has one, else the sign of the coarsest cell around it that was not refined.
  std::vector<bool> lattice_stable;  // lattice_points^2, i (x) slowest
};

/// A point of the finest lattice: i along x, j along y.
struct LatticePoint {
  int i = 0, j = 0;
  auto operator<=>(const LatticePoint&) const = default;
};

/// The finest lattice's points per axis, (coarse_points - 1) 2^levels + 1.
/// @throws std::invalid_argument on settings out of range (coarse_points >= 2, levels in
/// [0, 16], at most kMaxBoundaryLatticePoints per axis).
int boundary_lattice_points(const BoundaryTracingSettings& settings);
inline constexpr int kMaxBoundaryLatticePoints = 2049;

/// The coordinate of lattice index k of `points` along `range`, as a grid's linspace: the
/// last one exactly range.high.
double lattice_coordinate(PlaneRange range, int k, int points);

/// How far a trace has got on the rates known so far.
struct BoundaryTraceProgress {
  /// The level whose points are wanted: 0 the coarse grid, 1..levels the refinements.
  int level = 0;
  /// The points of that level whose rates are not known yet, in lattice order; empty when
  /// the trace is complete.
  std::vector<LatticePoint> missing;
  /// When complete, the trace; before, what the known points give (no polylines).
  TracedBoundary traced;
  bool complete() const { return missing.empty(); }
};

/// The trace as far as `known` (the rate of a lattice point, or nullopt when not evaluated)
/// takes it: the coarse grid, then each level's points, stopping at the first level with a
/// point not known. Which points a level wants depends only on the rates of the levels before
/// it, so an evaluator that runs each level's missing points (in any order, on any number of
/// workers) and calls this again traces exactly what trace_boundary traces.
/// @throws std::invalid_argument as boundary_lattice_points, or on an empty range.
BoundaryTraceProgress replay_boundary_trace(
    const std::function<std::optional<double>(LatticePoint)>& known, PlaneRange x, PlaneRange y,
    const BoundaryTracingSettings& settings);

/// The trace with f evaluated here: f is called once per distinct lattice point, in a fixed
/// order (coarse grid, then each level's new points in lattice order), so the trace depends
/// only on f, the ranges and the settings. @throws as replay_boundary_trace.
TracedBoundary trace_boundary(const std::function<double(double x, double y)>& rate, PlaneRange x,
                              PlaneRange y, const BoundaryTracingSettings& settings);

}  // namespace bikeofc::analysis
