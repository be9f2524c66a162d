#pragma once
// One 60 s closed-loop trial of [M] Fig 4 (MODEL.md section 4).

#include <array>
#include <variant>
#include <vector>

#include "bikeofc/core/lqg_design.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/core/trial_result.hpp"

namespace bikeofc::core {

/// The PD rider's laws as its five feedback paths (pd_feedback_terms).
using PdFeedbackPaths = std::array<PdFeedbackTerm, 5>;

/// A sweep point made ready to simulate: the spec and what its controller's law needs,
/// computed once and shared read-only by every trial (and thread) of the point: the OFC's
/// LQG design, or the PD rider's feedback paths at the speed it believes in.
struct PreparedPoint {
  PointSpec spec;
  std::variant<LqgDesign, PdFeedbackPaths> law;
  /// The OFC's design (BIKEOFC_CHECK: the point's controller is ofc).
  const LqgDesign& design() const;
};

/// Validates the spec and designs its controller.
/// @throws std::invalid_argument listing the FieldErrors of validate(spec).
/// @throws std::runtime_error if the DARE has no stabilising solution.
PreparedPoint prepare_point(const PointSpec& spec);

/// Runs one trial with the noise of `key`. Deterministic: the same point and key give the
/// same result bit for bit, whatever thread runs it. Allocates nothing.
TrialResult run_trial(const PreparedPoint& point, const TrialKey& key);

/// One sample per control interval (k = 0 is the initial state), for plots of a trial.
struct TraceSample {
  double time;
  Eigen::Matrix<double, 6, 1> state;
  Eigen::Matrix<double, 6, 1>
      estimate;           // the one the LQR gain is applied to (predicted, for predictive OFC)
  Eigen::Vector2d input;  // z = u + motor noise, held over the interval that follows
  double curvature;
  double cog_lean;
};
/// As run_trial, also recording the time series (the result is the same as run_trial's).
TrialResult run_trial_traced(const PreparedPoint& point, const TrialKey& key,
                             std::vector<TraceSample>& trace);

}  // namespace bikeofc::core
