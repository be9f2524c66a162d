#pragma once
// What a result must look like before it is stored: the coordinator trusts no worker's
// numbers blindly (a forged or corrupted result must never become a stored trial).
//
// A trial outcome of a point must be consistent with how core::run_trial ends a trial
// (core/src/trial.cpp, MODEL.md section 6 item 5):
//   - every number finite, RMS and maxima >= 0, run_seconds in [0, 1 day];
//   - fell implies skid; skid_time is present exactly when there was a skid, and is then
//     the end of the last interval, intervals x h;
//   - intervals in [1, N] (N = round(duration / h)), and N when the trial did not skid;
//   - a trial that did not fall stayed within the fall criterion at every recorded
//     interval: rms_steer <= max_steer_angle, and without a skid max_curvature <=
//     max_curvature; its lean RMS values are below 2 pi (a body that turned over is a fall);
//   - balance_metric present exactly on a bikebot point, and then finite and >= 0.
// A summary block ("store": "summary"; its shape, counts and bitmaps are checked on the
// wire, protocol/endpoints.cpp): each measure counted over its set (core::MeasureSet:
// trials - skids, skids, or every trial on a bikebot point and none elsewhere); an empty
// measure all zero; otherwise finite, min <= mean <= max (to rounding), 0 <= m2 <=
// count (max - min)^2 and m2 = 0 for one trial; the per-trial rules above on its extremes
// (every measure >= 0, a skid time within [h, N h], the steady trials' max_curvature and
// rms_steer within their thresholds and lean RMS below 2 pi); run_seconds in [0, 1 day] a
// trial.
// A stability outcome: a finite non-negative spectral radius, a positive dimension and the
// point's control interval; its continuous-time part, when present, a finite abscissa and a
// finite non-negative frequency and residual (or a NaN residual).

#include <optional>
#include <string>

#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/protocol/messages.hpp"

namespace bikeofc::coordinator {

/// Why `outcome` cannot be a trial of `point`; nullopt when it can.
std::optional<std::string> implausible_trial(const protocol::TrialOutcome& outcome,
                                             const core::PointSpec& point);

/// Why `block` cannot be a summary of trials of `point`; nullopt when it can.
std::optional<std::string> implausible_block(const core::TrialBlockSummary& block,
                                             const core::PointSpec& point);

/// Why `outcome` cannot be the stability analysis of `point`; nullopt when it can.
std::optional<std::string> implausible_stability(const protocol::StabilityOutcome& outcome,
                                                 const core::PointSpec& point);

}  // namespace bikeofc::coordinator
