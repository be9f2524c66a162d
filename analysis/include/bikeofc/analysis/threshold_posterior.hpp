#pragma once
// The grid posterior of a psychometric curve (psychometric.hpp) over (threshold, slope,
// lapse), from skid counts at stimulus levels, and the threshold's credible interval.
//
// Prior (ThresholdPrior, every field settable from the spec): independent, uniform over the
// grid, which is
//   threshold: `threshold_points` cells tiling u in [0, 1] (the axis range), each at its centre;
//   slope:     `slope_points` values log-spaced over [slope_min, slope_max] (per axis range; a
//              logistic of slope b rises from 10% to 90% over 4.39 / b of the range);
//   lapse:     `lapse_points` values evenly spaced over [0, lapse_max], one rate for both
//              asymptotes (lapse_low = lapse_high).
// The posterior depends on the counts alone, never on the order in which trials arrived.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/analysis/psychometric.hpp"

namespace bikeofc::analysis {

/// The bounds ThresholdPrior::error enforces (the spec's schema shows them too).
inline constexpr int kMinThresholdPoints = 2, kMaxThresholdPoints = 2000;
inline constexpr int kMinSlopePoints = 1, kMaxSlopePoints = 200;
inline constexpr int kMinLapsePoints = 1, kMaxLapsePoints = 20;
inline constexpr double kMaxLapse = 0.2;

struct ThresholdPrior {
  int threshold_points = 201;
  double slope_min = 2.0;
  double slope_max = 300.0;
  int slope_points = 64;
  double lapse_max = 0.02;
  int lapse_points = 3;

  /// Why the prior is invalid (naming the field and what is allowed), or nothing.
  std::optional<std::string> error() const;
  bool operator==(const ThresholdPrior&) const = default;
};

/// The model's grid and its skid probability at every candidate level, computed once and
/// shared by every posterior of the same shape, prior and levels.
class PsychometricGrid {
 public:
  /// `levels`: the candidate stimulus levels, as u in [0, 1]. The prior must be valid and the
  /// target in (0, 1) (std::invalid_argument otherwise).
  PsychometricGrid(PsychometricShape shape, ThresholdPrior prior, std::vector<double> levels);

  const PsychometricShape& shape() const { return shape_; }
  const ThresholdPrior& prior() const { return prior_; }
  const std::vector<double>& levels() const { return levels_; }
  std::size_t size() const { return thresholds_.size() * slopes_.size() * lapses_.size(); }
  /// Grid points of one threshold cell (they are contiguous, cell after cell).
  std::size_t points_per_threshold() const { return slopes_.size() * lapses_.size(); }

  double threshold(std::size_t point) const;
  double slope(std::size_t point) const;
  double lapse(std::size_t point) const;

  /// P(skid) at `level` for grid point `point`, kept within [1e-9, 1 - 1e-9] so that no
  /// outcome is impossible; and its logarithms.
  const double* skid_probabilities(std::size_t level) const;
  const double* log_skid(std::size_t level) const;
  const double* log_survive(std::size_t level) const;

 private:
  PsychometricShape shape_;
  ThresholdPrior prior_;
  std::vector<double> levels_;
  std::vector<double> thresholds_;
  std::vector<double> slopes_;
  std::vector<double> lapses_;
  std::vector<double> skid_;  // [level][point]
  std::vector<double> log_skid_;
  std::vector<double> log_survive_;
};

struct ThresholdEstimate {
  double threshold = 0.0;  // posterior median, u
  double lower = 0.0;      // equal-tailed credible interval, u
  double upper = 0.0;
  /// The fitted curve: the median threshold, the posterior geometric mean slope and the
  /// posterior mean lapse.
  PsychometricCurve curve;
};

class ThresholdPosterior {
 public:
  explicit ThresholdPosterior(std::shared_ptr<const PsychometricGrid> grid);

  const PsychometricGrid& grid() const { return *grid_; }

  /// Adds `skids` skids in `trials` trials at candidate level `level`.
  void observe(std::size_t level, std::int64_t skids, std::int64_t trials);
  /// Adds a fantasised trial at `level` whose outcome is a skid with probability `p`: the
  /// likelihood P(skid)^p P(survive)^(1 - p), which the placement of a round uses for levels
  /// chosen but not yet run.
  void observe_expected(std::size_t level, double p);

  /// The normalised posterior weight of every grid point.
  const std::vector<double>& weights() const;
  /// The posterior marginal of the threshold, one entry per threshold cell.
  std::vector<double> threshold_marginal() const;
  /// The posterior predictive P(skid) at `level`.
  double predicted_skid_probability(std::size_t level) const;
  /// The median and the equal-tailed interval of the threshold at `credibility` in (0, 1),
  /// each cell's mass spread evenly over the cell.
  ThresholdEstimate estimate(double credibility) const;

 private:
  std::shared_ptr<const PsychometricGrid> grid_;
  std::vector<double> log_posterior_;
  mutable std::vector<double> weights_;
  mutable bool weights_current_ = false;
};

}  // namespace bikeofc::analysis
