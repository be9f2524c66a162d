#pragma once
// What a trial reports, recorded interval by interval: shared by the scalar trial (trial.cpp)
// and each lane of the batched one (batched_trial.cpp).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bikeofc/core/trial_result.hpp"
#include "bikeofc/core/trial_settings.hpp"
#include "integrators.hpp"

namespace bikeofc::core {

// The per-trial results of MODEL.md section 4, accumulated over the samples after each
// interval (section 6 item 6), and the end of a trial by skid or fall (item 5).
class TrialOutcomeRecorder {
 public:
  explicit TrialOutcomeRecorder(const TrialSettings& settings) : settings_(settings) {}

  /// Records the state after interval k (time t); true when the trial ends there.
  bool end_of_interval(int k, double t, const State& x, double kappa, double lean) {
    result_.intervals = k + 1;
    const bool finite = x.allFinite() && std::isfinite(kappa) && std::isfinite(lean);
    const bool fell = !finite || std::abs(x(1)) > std::numbers::pi / 2 ||
                      std::abs(x(0)) > settings_.max_steer_angle;
    if (finite) {
      sum_lean2_ += lean * lean;
      sum_steer2_ += x(0) * x(0);
      sum_upper2_ += x(2) * x(2);
      result_.max_curvature = std::max(result_.max_curvature, std::abs(kappa));
      result_.max_steer_rate = std::max(result_.max_steer_rate, std::abs(x(3)));
    }
    if (fell || std::abs(kappa) > settings_.max_curvature) {
      result_.skid = true;
      result_.fell = fell;
      result_.skid_time = t;
      return true;
    }
    return false;
  }

  TrialResult finish() {
    const double samples = std::max(1, result_.intervals);
    result_.rms_cog_lean = std::sqrt(sum_lean2_ / samples);
    result_.rms_steer = std::sqrt(sum_steer2_ / samples);
    result_.rms_upper_lean = std::sqrt(sum_upper2_ / samples);
    return result_;
  }

 private:
  const TrialSettings& settings_;
  TrialResult result_;
  double sum_lean2_ = 0.0, sum_steer2_ = 0.0, sum_upper2_ = 0.0;
};

}  // namespace bikeofc::core
