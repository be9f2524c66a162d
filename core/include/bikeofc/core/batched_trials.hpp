#pragma once
// The trials of one point run side by side, one per SIMD lane (issue 13): the same results,
// bit for bit, as run_trial on each key alone.

#include <span>
#include <string>
#include <vector>

#include "bikeofc/core/trial.hpp"

namespace bikeofc::core {

/// Whether run_trials batches this point's trials: the OFC (any delays and compensation) on
/// the SDP or the BDP and [W]'s PD rider on the SDP or the bikebot, in a build whose Eigen
/// products the lanes reproduce (portable SSE2, no FMA). Otherwise it runs them one by one.
bool batched_trials_cover(const PreparedPoint& point);

/// The lane widths run_trials_in_lanes offers on this build and CPU, narrowest first: 1
/// (doubles), 2 (SSE2) and, in the portable x86-64 build on a CPU that has them, 4 (AVX2) and
/// 8 (AVX-512). Each gives the same bits; they differ in speed alone.
std::vector<int> batched_lane_widths();

/// The instruction set of a width of batched_lane_widths(): "doubles", "sse2", "avx2",
/// "avx512".
std::string lane_isa_name(int width);

/// The environment variable that picks run_trials' instruction set by its lane_isa_name (for
/// benchmarks and for comparing paths); unset, the widest the CPU runs.
inline constexpr const char* trial_isa_variable = "BIKEOFC_TRIAL_ISA";

/// The lane width run_trials uses in this process, chosen once, at the first call: so that a
/// worker never mixes paths. Recorded with every result in build_flags().
/// @throws std::invalid_argument if trial_isa_variable names no instruction set this build
/// and CPU run (the message lists those that it does).
int trial_lane_width();

/// results[i] = run_trial(point, keys[i]) bit for bit, for every i; the trials run in lanes
/// of trial_lane_width() where batched_trials_cover(point). Allocates nothing.
/// @pre results.size() == keys.size()
void run_trials(const PreparedPoint& point, std::span<const TrialKey> keys,
                std::span<TrialResult> results);

/// As run_trials, in lanes of `width` (one of batched_lane_widths()), for tests and benchmarks.
/// @pre batched_trials_cover(point)
void run_trials_in_lanes(const PreparedPoint& point, std::span<const TrialKey> keys,
                         std::span<TrialResult> results, int width);

}  // namespace bikeofc::core
