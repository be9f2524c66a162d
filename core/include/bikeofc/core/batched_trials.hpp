#pragma once
// The trials of one point run side by side, one per SIMD lane (issue 13): the same results,
// bit for bit, as run_trial on each key alone.

#include <span>
#include <vector>

#include "bikeofc/core/trial.hpp"

namespace bikeofc::core {

/// Whether run_trials batches this point's trials: the OFC (any delays and compensation) on
/// the SDP or the BDP, in a build whose Eigen products the lanes reproduce (portable SSE2, no
/// FMA). Otherwise, and for the PD rider and the bikebot, it runs them one by one.
bool batched_trials_cover(const PreparedPoint& point);

/// The lane widths run_trials_in_lanes offers: 1 and this build's SIMD width (2 with SSE2).
std::vector<int> batched_lane_widths();

/// results[i] = run_trial(point, keys[i]) bit for bit, for every i; the trials run in lanes
/// of this build's widest width where batched_trials_cover(point). Allocates nothing.
/// @pre results.size() == keys.size()
void run_trials(const PreparedPoint& point, std::span<const TrialKey> keys,
                std::span<TrialResult> results);

/// As run_trials, in lanes of `width` (one of batched_lane_widths()), for tests and benchmarks.
/// @pre batched_trials_cover(point)
void run_trials_in_lanes(const PreparedPoint& point, std::span<const TrialKey> keys,
                         std::span<TrialResult> results, int width);

}  // namespace bikeofc::core
