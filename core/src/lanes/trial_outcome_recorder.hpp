#pragma once
// What a trial reports, recorded interval by interval, one trial per lane of the lane type
// (lanes.hpp; batched_trial_kernel.hpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bikeofc/core/trial_result.hpp"
#include "bikeofc/core/trial_settings.hpp"
#include "lane_algebra.hpp"

namespace bikeofc::core {

// The per-trial results of MODEL.md section 4, accumulated over the samples after each
// interval (section 6 item 6), and the end of a trial by skid or fall (item 5), one trial per
// lane: each lane's sums and maxima are its own trial's.
template <typename V>
class LaneOutcomeRecorder {
 public:
  using Mask = typename Lanes<V>::Mask;
  struct Ending {
    Mask ended;  // skidded or fell at this interval
    Mask fell;
  };

  /// `balance_metric`: the plant has [W]'s balancing torque (the bikebot), so the trials
  /// report BM and end_of_interval is given the torque.
  explicit LaneOutcomeRecorder(const TrialSettings& settings, bool balance_metric = false)
      : settings_(settings), balance_metric_(balance_metric) {}

  /// A new trial in `lane`: nothing recorded yet.
  void start_lane(int lane) {
    for (V* value : {&sum_lean2_, &sum_steer2_, &sum_upper2_, &max_curvature_, &max_steer_rate_,
                     &sum_balance_})
      set_lane(*value, lane, 0.0);
  }

  /// Records, in the `recording` lanes, the states x after an interval with their path
  /// curvatures and CoG leans (and [W]'s balancing torque F, when the recorder keeps BM);
  /// which of those lanes' trials end there.
  Ending end_of_interval(const LaneState<V>& x, const V& kappa, const V& lean,
                         const Mask& recording, const V& balance_torque = V(0.0)) {
    const auto finite_value = [](const V& v) {
      return lane_abs(v) <= std::numeric_limits<double>::max();  // false for inf and NaN
    };
    Mask finite = finite_value(kappa) & finite_value(lean);
    for (const V& value : x) finite = finite & finite_value(value);
    const Mask fell = (!finite) | (lane_abs(x[1]) > std::numbers::pi / 2) |
                      (lane_abs(x[0]) > settings_.max_steer_angle);
    const Mask update = recording & finite;
    // std::max(a, b) is a < b ? b : a.
    const auto maximum = [](const V& a, const V& b) { return lane_select(a < b, b, a); };
    sum_lean2_ = lane_select(update, sum_lean2_ + lean * lean, sum_lean2_);
    sum_steer2_ = lane_select(update, sum_steer2_ + x[0] * x[0], sum_steer2_);
    sum_upper2_ = lane_select(update, sum_upper2_ + x[2] * x[2], sum_upper2_);
    max_curvature_ = lane_select(update, maximum(max_curvature_, lane_abs(kappa)), max_curvature_);
    max_steer_rate_ =
        lane_select(update, maximum(max_steer_rate_, lane_abs(x[3])), max_steer_rate_);
    // BM (12): sum |F| from 0 in interval order, as balance_metric() over the trace.
    if (balance_metric_)
      sum_balance_ = lane_select(update, sum_balance_ + lane_abs(balance_torque), sum_balance_);
    const Mask ended = recording & (fell | (lane_abs(kappa) > settings_.max_curvature));
    return {ended, Mask(recording & fell)};
  }

  /// Lane `lane`'s result after `intervals` recorded intervals; `skid` and `fell` as its last
  /// end_of_interval said, at time `t`.
  TrialResult result(int lane, int intervals, bool skid, bool fell, double t) const {
    const auto at = [lane](const V& v) {
      return Lanes<V>::to_array(v)[static_cast<std::size_t>(lane)];
    };
    TrialResult r;
    r.intervals = intervals;
    r.skid = skid;
    r.fell = fell;
    if (skid) r.skid_time = t;
    const double samples = std::max(1, intervals);
    r.rms_cog_lean = std::sqrt(at(sum_lean2_) / samples);
    r.rms_steer = std::sqrt(at(sum_steer2_) / samples);
    r.rms_upper_lean = std::sqrt(at(sum_upper2_) / samples);
    r.max_curvature = at(max_curvature_);
    r.max_steer_rate = at(max_steer_rate_);
    if (balance_metric_) r.balance_metric = at(sum_balance_) / samples;
    return r;
  }

 private:
  const TrialSettings& settings_;
  bool balance_metric_;
  // Parentheses: a braced batch{0.0} would read one value per lane from the list.
  V sum_lean2_ = V(0.0), sum_steer2_ = V(0.0), sum_upper2_ = V(0.0), max_curvature_ = V(0.0),
    max_steer_rate_ = V(0.0), sum_balance_ = V(0.0);
};

/// Whether the trials on Plant (a lane plant) report [W]'s BM: the plant has the
/// balancing torque F of (11) (BikebotImposedSteerLanes).
template <typename Plant>
inline constexpr bool has_balance_torque = requires {
  &Plant::balance_torque;
};

}  // namespace bikeofc::core
