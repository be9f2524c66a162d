#pragma once
// The trials of one point in process, as `bikeofc trial` and Python's bikeofc.trial run them:
// through core::run_trials (the batched kernel, as a worker runs them), split over threads.

#include <cstdint>
#include <vector>

#include "bikeofc/core/trial.hpp"

namespace bikeofc::cli {

/// Trials 0..count-1 of `point`, trial i keyed {seed, point_index, i}: result i equals
/// core::run_trial of that key bit for bit, whatever `threads`, since every batch is a whole
/// number of lanes and each trial is keyed by its index alone.
/// @pre count >= 0, threads >= 1
std::vector<core::TrialResult> run_point_trials(const core::PreparedPoint& point,
                                                std::uint64_t seed, std::uint64_t point_index,
                                                std::int64_t count, int threads);

}  // namespace bikeofc::cli
