#pragma once
// Everything one closed-loop trial reports (MODEL.md section 4), and its field list.

#include <cstdint>
#include <optional>

#include "bikeofc/core/record_fields.hpp"

namespace bikeofc::core {

/// Identifies one trial's random stream: the same key gives the same noise, bit for bit,
/// on any machine running the same build.
struct TrialKey {
  std::uint64_t seed = 0;   // experiment seed
  std::uint64_t point = 0;  // sweep point index
  std::uint64_t trial = 0;  // trial index within the point
};

struct TrialResult {
  bool skid = false;
  bool fell = false;
  std::optional<double> skid_time;  // present exactly when skid
  double rms_cog_lean = 0.0;
  double max_curvature = 0.0;
  double max_steer_rate = 0.0;
  double rms_steer = 0.0;
  double rms_upper_lean = 0.0;
  std::optional<double> balance_metric;  // [W]'s BM: the bikebot's trials only
  std::int32_t intervals = 0;
  bool operator==(const TrialResult&) const = default;  // NaN differs from itself, as for double
};

/// The fields of TrialResult, each once (their meaning is here, not beside the members). The
/// list applies X to (member, name, unit, help): protocol/ pairs each member with the IDL
/// TrialOutcome member of the same name.
#define BIKEOFC_TRIAL_RESULT_FIELDS(X)                                                           \
  X(skid, "skid", "",                                                                            \
    "the trial ended early: |kappa| > max_curvature, or a fall (a fall counts as a "             \
    "skid in [M]'s percentages)")                                                                \
  X(fell, "fell", "", "|phi1| > pi/2, |delta| > max_steer_angle, or a state that is not finite") \
  X(skid_time, "skid_time", "s", "time of the first skid or fall; absent when there was none")   \
  X(rms_cog_lean, "rms_cog_lean", "rad", "RMS of the combined CoG lean angle theta_c")           \
  X(max_curvature, "max_curvature", "1/m", "largest |kappa|")                                    \
  X(max_steer_rate, "max_steer_rate", "rad/s", "largest |d delta / dt|")                         \
  X(rms_steer, "rms_steer", "rad", "RMS of the steering angle delta")                            \
  X(rms_upper_lean, "rms_upper_lean", "rad", "RMS of the upper-body lean angle phi2")            \
  X(balance_metric, "balance_metric", "N m",                                                     \
    "[W]'s balance metric BM (Eqs 11-12): mean |F| over the interval ends up to the trial's "    \
    "end (a skid included); absent except on the bikebot")                                       \
  X(intervals, "intervals", "", "control intervals simulated (N when the trial ran to the end)")

template <>
struct RecordFields<TrialResult> {
  using Record = TrialResult;
  static constexpr std::tuple fields{BIKEOFC_TRIAL_RESULT_FIELDS(BIKEOFC_RECORD_FIELD)};
};
static_assert(field_count<TrialResult> == member_count<TrialResult>(),
              "every member of TrialResult is listed");

}  // namespace bikeofc::core
