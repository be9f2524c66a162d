#pragma once
// A block of trials as sufficient statistics ("store": "summary", issue 31): what a worker
// returns instead of the trial rows when nobody wants a row per trial. A block is the trials
// [64 k, 64 k + 64) of one point (fewer at the point's end, never more); its counts and outcome
// bitmaps are exact, and each measure's count, mean, centred sum of squares (Welford's update,
// trial by trial in trial order), minimum and maximum are a function of the block's trials
// alone. Blocks are aligned to trial indices, not to jobs: whatever the job size, worker or
// batch, a point's blocks are the same bits, so what a reader merges from them (Chan et al.'s
// pairwise rule, schemas/results.sql's point_sums) does not depend on how the work was cut.

#include <cstdint>
#include <span>
#include <vector>

#include "bikeofc/core/trial_result.hpp"

namespace bikeofc::core {

/// Trials per summary block; a block's outcome bitmaps are one 64-bit word each.
inline constexpr std::int64_t kSummaryBlockTrials = 64;

/// One measure over a set of trials. All zero for an empty set.
struct MeasureMoments {
  std::int64_t count = 0;
  double mean = 0.0;
  double m2 = 0.0;  // sum of (x - mean)^2
  double min = 0.0;
  double max = 0.0;
  /// Welford's update: exact for the count, min and max; the mean and m2 within a few ulps
  /// of the two-pass values.
  void add(double x);
  bool operator==(const MeasureMoments&) const = default;
};

/// Which trials a measure of a block is taken over: the set each reader averages it over
/// (point_summary: [M]'s measures over the trials without skid, [W]'s BM over every trial
/// that has one, the skid time over the skidded trials).
enum class MeasureSet { steady, skidded, present };

struct TrialBlockSummary {
  std::int64_t first_trial = 0;  // a multiple of kSummaryBlockTrials
  std::int32_t trials = 0;       // 1..kSummaryBlockTrials
  std::int32_t skids = 0;
  std::int32_t falls = 0;
  std::uint64_t skid_bits = 0;  // bit k: trial first_trial + k skidded (falls included)
  std::uint64_t fell_bits = 0;  // bit k: trial first_trial + k fell (a subset of skid_bits)
  MeasureMoments skid_time;
  MeasureMoments rms_cog_lean;
  MeasureMoments max_curvature;
  MeasureMoments max_steer_rate;
  MeasureMoments rms_steer;
  MeasureMoments rms_upper_lean;
  MeasureMoments balance_metric;
  double run_seconds = 0.0;  // the block's trials' run time, summed
  bool operator==(const TrialBlockSummary&) const = default;
};

/// The measures of a block, each once: X(member, set). The member names a member of both
/// TrialBlockSummary and TrialResult (whose field list gives its unit and meaning); the SQL
/// columns (trial_blocks.<member>_count, _mean, _m2, _min, _max) and the IDL members follow it.
#define BIKEOFC_SUMMARY_MEASURES(X)                      \
  X(skid_time, ::bikeofc::core::MeasureSet::skidded)     \
  X(rms_cog_lean, ::bikeofc::core::MeasureSet::steady)   \
  X(max_curvature, ::bikeofc::core::MeasureSet::steady)  \
  X(max_steer_rate, ::bikeofc::core::MeasureSet::steady) \
  X(rms_steer, ::bikeofc::core::MeasureSet::steady)      \
  X(rms_upper_lean, ::bikeofc::core::MeasureSet::steady) \
  X(balance_metric, ::bikeofc::core::MeasureSet::present)

/// The first trial of the block that holds `trial`.
inline std::int64_t block_start(std::int64_t trial) { return trial - trial % kSummaryBlockTrials; }

/// The blocks of consecutive trials first_trial.. (results[i] is trial first_trial + i, which
/// ran for run_seconds[i]), cut at multiples of kSummaryBlockTrials: whole blocks when
/// first_trial is a block start and the run ends at a block end or at the point's end.
std::vector<TrialBlockSummary> summarize_trials(std::int64_t first_trial,
                                                std::span<const TrialResult> results,
                                                std::span<const double> run_seconds);

}  // namespace bikeofc::core
