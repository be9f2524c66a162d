#pragma once
// What the figure of a threshold experiment shows, computed once for `bikeofc plot`
// (threshold_plot.hpp) and the dashboard (dashboard_sources.hpp): per grid point its trials
// binned by stimulus level, and each stored threshold's fitted psychometric curve sampled
// over its edge's part of the range (analysis/psychometric.hpp, docs/ADAPTIVE.md).

#include <cstdint>
#include <vector>

#include "bikeofc/spec/computation.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// A stimulus level of a grid point that has trials stored.
struct ThresholdLevel {
  std::int64_t level = 0;
  double stimulus = 0.0;          // spec::threshold_level: the sweep's value, bit for bit
  storage::PointSummary summary;  // its sweep point: skid_pct and the Wilson 95% interval
};

/// The levels of `grid_point` with at least one trial, in level order. `points`: the
/// experiment's point summaries, point = grid_point * levels + level (the stimulus is the
/// sweep's last, fastest axis).
std::vector<ThresholdLevel> threshold_levels(const spec::ThresholdComputation& computation,
                                             std::int64_t grid_point,
                                             const std::vector<storage::PointSummary>& points);

/// One point of a fitted curve: P(skid) at a stimulus value.
struct CurveSample {
  double stimulus = 0.0;
  double skid_probability = 0.0;
};

/// The samples per fitted curve of the figure, evenly spaced in u (log-spaced in the stimulus
/// on a log axis).
constexpr int fitted_curve_samples = 200;

/// The fitted curve of a stored threshold: the model of its edge (link, direction, target)
/// with the stored threshold, slope and lapse (at both ends), at `samples + 1` stimuli evenly
/// spaced in u over the edge's part of the range. Empty for an edge the experiment does not
/// have (a row of another spec).
std::vector<CurveSample> fitted_curve(const spec::ThresholdComputation& computation,
                                      const storage::StoredThreshold& threshold,
                                      int samples = fitted_curve_samples);

}  // namespace bikeofc::cli
