#pragma once
// Everything one closed-loop trial reports (MODEL.md section 4).

#include <cstdint>

namespace bikeofc::core {

/// Identifies one trial's random stream: the same key gives the same noise, bit for bit,
/// on any machine running the same build.
struct TrialKey {
  std::uint64_t seed = 0;   // experiment seed
  std::uint64_t point = 0;  // sweep point index
  std::uint64_t trial = 0;  // trial index within the point
};

struct TrialResult {
  bool skid = false;            // |kappa| > max_curvature, or fell (counts as skid in [M]'s %)
  bool fell = false;            // |phi1| > pi/2, |delta| > max_steer_angle, or non-finite state
  double skid_time = -1.0;      // [s] time of the first skid or fall; -1 when none
  double rms_cog_lean = 0.0;    // [rad] RMS of the combined CoG lean angle theta_c
  double max_curvature = 0.0;   // [1/m] max |kappa|
  double max_steer_rate = 0.0;  // [rad/s] max |d delta / dt|
  double rms_steer = 0.0;       // [rad] RMS of delta
  double rms_upper_lean = 0.0;  // [rad] RMS of phi2
  std::int32_t intervals = 0;   // control intervals simulated (N when the trial ran to the end)
};

}  // namespace bikeofc::core
