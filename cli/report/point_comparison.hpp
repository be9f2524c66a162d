#pragma once
// The comparison of two sweep points from their stored trials: the difference in skid
// probability and in the mean RMS lean and maximum curvature over trials without skid, with
// confidence intervals. When both points' trials are driven by common random numbers (the
// same seed, dt and duration, and "random_numbers": "common"), trial k of one pairs with
// trial k of the other and the intervals are the paired ones (Newcombe's hybrid score
// interval, McNemar's exact test, the paired t interval); otherwise the points are
// independent samples (Newcombe's unpaired interval, Welch's t). A "store": "summary" point
// keeps each trial's skid outcome (so the skid comparison is the same, paired or not) but
// no per-trial measures: its measures are compared by Welch's t from its aggregates, also
// when the skids are paired. `bikeofc compare` prints
// one; `bikeofc plot --differences` draws them along an axis.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bikeofc/analysis/comparison.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// One side of a comparison: a point of a trials experiment and what is stored of it, of
/// either store form: every stored trial's skid outcome (from its row or its summary block's
/// bitmap); the trial rows themselves, or ("store": "summary") the point's aggregates.
struct ComparedPoint {
  std::string label;  // "EXP:POINT"
  storage::ExperimentRow experiment;
  spec::SweepPoint point;
  std::map<std::int64_t, bool> skids;                // by trial index
  std::map<std::int64_t, core::TrialResult> trials;  // by trial index; none when summarized
  std::optional<storage::PointSummary> summary;      // a summary experiment's point only
  std::size_t stored() const { return skids.size(); }
};

/// The point named "EXP:POINT" with its trials; a UsageError names what is wrong.
ComparedPoint read_compared_point(storage::ResultStore& store, const std::string& text,
                                  const std::string& db);

/// Every point of a trials experiment with its stored trials, in point order (one query).
std::vector<ComparedPoint> read_compared_points(storage::ResultStore& store,
                                                const storage::ExperimentRow& experiment);

struct MeasureComparison {
  std::string name;  // a TrialResult field: rms_cog_lean, max_curvature
  double mean_a, mean_b;
  analysis::MeanDifference difference;
};

struct PointComparison {
  bool paired = false;
  std::string unpaired_because;
  std::int64_t trials_a = 0, trials_b = 0, skids_a = 0, skids_b = 0;
  analysis::PairedCounts counts;  // paired only
  analysis::Interval skid_interval{0, 0};
  double mcnemar_p = 0.0;  // paired only
  // The measures with at least 2 values on each side, in the order rms_cog_lean,
  // max_curvature.
  std::vector<MeasureComparison> measures;
  std::int64_t steady = 0;       // pairs (or the smaller sample) without skid
  bool measures_paired = false;  // paired, and both points have trial rows

  double skid_difference() const {
    return double(skids_a) / double(trials_a) - double(skids_b) / double(trials_b);
  }
  std::string skid_method() const;
  std::string mean_method() const;
};

/// a against b at `confidence` (two-sided). Throws UsageError when paired points share no
/// trial index.
PointComparison compare_points(const ComparedPoint& a, const ComparedPoint& b, double confidence);

}  // namespace bikeofc::cli
