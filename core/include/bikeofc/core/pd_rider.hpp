#pragma once
// The delayed PD rider of Wang, Yi and Liu [W] (MODEL.md section 5): the steering angle and
// the hip torque as delayed proportional-derivative feedback of the bicycle's roll
// phi_b = phi1 and the upper body's roll relative to the bicycle phi_h = phi2 - phi1.
//   delta(t) = (1/v^2) [kb1 phi_b(t-tau3) + kb2 phi_b'(t-tau4) + kb3 phi_h(t-tau3) + kb4
//   phi_h'(t-tau4)] u_h(t)   = kh0 phi_h(t) + kh1 phi_b(t-tau1) + kh2 phi_b'(t-tau2) + kh3
//   phi_h(t-tau1) + kh4 phi_h'(t-tau2)
// The steering angle is imposed on the plant; u_h is the hip torque T_phi.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>

namespace bikeofc::core {

/// [W]'s gains, in [W]'s units: kh in N m/rad and N m s/rad, kb in m^2/s^2 and m^2/s.
struct PdRiderGains {
  double kh0, kh1, kh2, kh3, kh4;
  double kb1, kb2, kb3, kb4;
};

/// [W]'s delays, in seconds: tau1, tau2 of the hip (angle, rate), tau3, tau4 of the steering.
struct PdRiderDelays {
  double tau1, tau2, tau3, tau4;
};

struct PdRider {
  PdRiderGains gains;
  PdRiderDelays delays;
};

/// The five riders of [W] Tables I and II, and the three parameter sets of [W] Fig 11 derived
/// from them (MODEL.md section 5): the mean over the five riders, and the gains one standard
/// deviation below and above it (delays at the mean).
enum class RiderSubject { A, B, C, D, E, mean, mean_minus_sd, mean_plus_sd };
inline constexpr std::array<RiderSubject, 5> rider_subjects{
    RiderSubject::A, RiderSubject::B, RiderSubject::C, RiderSubject::D, RiderSubject::E};

/// A subject's mean identified gains and delays ([W] Tables I-II; tests compare them with
/// tests/reference/wang_yi_liu_tables.json), or one of the derived sets.
PdRider wang_yi_liu_subject(RiderSubject subject);
/// The standard deviation of each gain over all of [W]'s identifications, pooled over the
/// five riders with equal weight: sqrt(mean of the riders' variances + variance of their
/// means). It is the one-sd step of the sets mean_minus_sd and mean_plus_sd.
PdRiderGains wang_yi_liu_pooled_gain_sd();
const char* to_string(RiderSubject subject);
std::optional<RiderSubject> parse_rider_subject(std::string_view name);
/// The subject whose mean gains and delays `rider` equals exactly, if any.
std::optional<RiderSubject> matching_subject(const PdRider& rider);

/// One delayed feedback path of the rider: u(t) += gain x(t - delay), with x the 6-state of
/// the SDP and u = [delta, T_phi].
struct PdFeedbackTerm {
  double delay;  // [s]
  Eigen::Matrix<double, 2, 6> gain;
};

/// The rider's laws as five feedback paths (delays 0, tau1, tau2, tau3, tau4, in this
/// order), with the steering gains divided by `rider_speed`^2 (the speed the rider
/// believes in). Used by the trial, the discrete and the continuous stability analysis,
/// so the three agree on what the rider does.
std::array<PdFeedbackTerm, 5> pd_feedback_terms(const PdRider& rider, double rider_speed);

}  // namespace bikeofc::core
