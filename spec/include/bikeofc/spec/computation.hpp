#pragma once
// What an experiment computes at each sweep point: closed-loop trials, or the linear stability
// analysis of the point's delayed closed loop (core::point_stability; "kind": "stability").
// An analysis is not a trial: a stability experiment has no trial count, and its progress
// counts points analysed. A threshold experiment ("kind": "threshold", docs/ADAPTIVE.md) runs
// trials too, but places them itself, round by round, at levels of its stimulus axis. A
// boundary experiment ("kind": "boundary") analyses points as a stability one does, but only
// those its trace of the stable region's boundary asks for, level by level.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "bikeofc/analysis/boundary_tracing.hpp"
#include "bikeofc/analysis/psychometric.hpp"
#include "bikeofc/analysis/threshold_posterior.hpp"

namespace bikeofc::spec {

/// What a trials experiment stores ("store"): a row per trial, or per point each block of
/// core::kSummaryBlockTrials trials as sufficient statistics (core/trial_summary.hpp), for
/// sweeps whose per-trial rows nobody reads (issue 31).
enum class TrialStore { trials, summary };
/// As specs spell it: "trials", "summary".
const char* store_name(TrialStore store);
const std::vector<std::string_view>& store_names();

/// trials_per_point closed-loop trials of each point (trial noise = f(seed, point, trial)).
struct TrialsComputation {
  std::int64_t trials_per_point = 0;
  TrialStore store = TrialStore::trials;
  bool operator==(const TrialsComputation&) const = default;
};

/// One linear stability analysis of each point.
struct StabilityComputation {
  bool operator==(const StabilityComputation&) const = default;
};

/// Adaptive threshold estimation (the spec's "threshold" object, docs/ADAPTIVE.md): the
/// stimulus axis is the last, fastest axis of the sweep, `levels` points from the range's low
/// end to its high end, and every point of the other axes (a grid point) has one threshold, or
/// two for a window: a falling edge on [low, window_inside] and a rising one on
/// [window_inside, high].
struct ThresholdComputation {
  std::string stimulus;  // a numeric point parameter
  analysis::StimulusAxis axis;
  std::int64_t levels = 41;
  analysis::PsychometricShape shape;  // its direction is that of a one-sided threshold
  std::optional<double> window_inside;
  std::optional<double> interval_width;  // stop when upper - lower <= this (stimulus units)
  std::int64_t trial_budget = 10'000;    // per threshold
  std::int64_t round_size = 32;          // trials per threshold per round
  double credibility = 0.95;
  analysis::ThresholdPrior prior;
  bool operator==(const ThresholdComputation&) const = default;

  /// Thresholds per grid point: 1, or 2 for a window.
  std::int64_t thresholds_per_grid_point() const { return window_inside ? 2 : 1; }
};

/// Boundary tracing in a plane (the spec's "boundary" object, docs/ADAPTIVE.md): its two
/// parameters are the sweep's last two axes, x then y (fastest), each the finest lattice of
/// the trace (analysis::boundary_lattice_points), so every lattice point is a sweep point and
/// its analysis an ordinary stability row; every point of the other axes (a grid point) has
/// its own boundary. Only the points the trace asks for are analysed.
struct BoundaryComputation {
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

using Computation = std::variant<TrialsComputation, StabilityComputation, ThresholdComputation,
                                 BoundaryComputation>;

/// The kind as specs ("kind") and the store (experiments.kind) spell it: "trials",
/// "stability", "threshold", "boundary".
const char* kind_name(const Computation& computation);
/// The kind names, in the variant's order.
const std::vector<std::string_view>& kind_names();
/// The computation of kind `kind` (kind_name's inverse) as the store keeps it: a trials
/// computation takes trials_per_point, the others none; a threshold computation is read from
/// the "threshold" object of `spec_json`, the experiment's document. std::nullopt for an
/// unknown kind, a trial count given (or missing) where the kind has none (needs one), or a
/// threshold (boundary) object that does not parse.
std::optional<Computation> computation_of_kind(std::string_view kind,
                                               std::optional<std::int64_t> trials_per_point,
                                               std::string_view spec_json);
/// The trial count of a trials computation; std::nullopt for the other kinds.
std::optional<std::int64_t> trials_per_point(const Computation& computation);
/// The most results an experiment of `points` sweep points stores: points x trials, one
/// analysis per point (for a boundary, at most every lattice point), or each threshold's
/// trial budget.
std::int64_t results_total(const Computation& computation, std::int64_t points);
/// What the results are called in progress output: "trials" or "analyses".
const char* results_noun(const Computation& computation);
/// Whether the experiment stores summary blocks rather than trial rows.
bool stores_summaries(const Computation& computation);
/// Whether each result is a point's stability analysis (a stability or boundary experiment).
bool analyses_points(const Computation& computation);

}  // namespace bikeofc::spec
