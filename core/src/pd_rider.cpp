// [W]'s delayed PD rider: subject tables and its feedback paths (MODEL.md section 5).

#include "bikeofc/core/pd_rider.hpp"

#include <cmath>
#include <iterator>

namespace bikeofc::core {
namespace {

// [W] Tables I and II: each subject's identified gains (mean and standard deviation over
// the subject's trials) and mean delays in ms.
struct SubjectRow {
  RiderSubject subject;
  PdRiderGains gains;
  PdRiderGains gains_sd;
  double tau_ms[4];
};

constexpr SubjectRow kSubjects[] = {
    {RiderSubject::A,
     {-96.3, -66.2, -8.23, -139.0, -19.6, 10.15, 1.24, 0.90, 0.92},
     {6.03, 8.37, 0.85, 6.55, 0.75, 0.54, 0.851, 0.20, 0.36},
     {163, 53, 200, 160}},
    {RiderSubject::B,
     {-97.7, -71.5, -7.13, -135.0, -13.0, 10.53, 1.13, 0.83, 1.18},
     {7.50, 8.03, 6.03, 3.51, 2.27, 0.51, 0.067, 0.06, 0.13},
     {147, 47, 190, 150}},
    {RiderSubject::C,
     {-99.5, -74.6, -10.3, -111.0, -17.7, 9.13, 1.62, 1.33, 1.01},
     {12.0, 9.88, 1.56, 22.6, 5.87, 0.28, 0.269, 0.42, 0.25},
     {140, 45, 190, 140}},
    {RiderSubject::D,
     {-81.0, -84.0, -4.2, -85.0, -11.7, 10.06, 1.07, 0.79, 1.00},
     {3.82, 8.78, 1.84, 5.66, 2.40, 0.15, 0.028, 0.23, 0.28},
     {145, 40, 170, 120}},
    {RiderSubject::E,
     {-80.0, -81.9, -9.0, -75.7, -16.9, 10.10, 1.605, 1.30, 1.18},
     {3.54, 5.51, 0.95, 4.96, 1.31, 0.64, 0.478, 0.28, 0.32},
     {135, 45, 130, 100}},
};
constexpr double kRiderCount = std::size(kSubjects);

// The nine gains, so that the derived sets are formed gain by gain.
constexpr double PdRiderGains::*kGainMembers[] = {
    &PdRiderGains::kh0, &PdRiderGains::kh1, &PdRiderGains::kh2,
    &PdRiderGains::kh3, &PdRiderGains::kh4, &PdRiderGains::kb1,
    &PdRiderGains::kb2, &PdRiderGains::kb3, &PdRiderGains::kb4};

const SubjectRow& row(RiderSubject subject) {
  for (const SubjectRow& r : kSubjects) {
    if (r.subject == subject) return r;
  }
  return kSubjects[0];
}

PdRider measured_subject(const SubjectRow& r) {
  return {r.gains,
          {r.tau_ms[0] / 1000.0, r.tau_ms[1] / 1000.0, r.tau_ms[2] / 1000.0, r.tau_ms[3] / 1000.0}};
}

// Sums first, one division last, so that the mean of round table values prints round.
PdRider mean_rider() {
  PdRiderGains gains{};
  double tau_ms[4] = {};
  for (const SubjectRow& r : kSubjects) {
    for (const auto member : kGainMembers) gains.*member += r.gains.*member;
    for (int i = 0; i < 4; ++i) tau_ms[i] += r.tau_ms[i];
  }
  for (const auto member : kGainMembers) gains.*member /= kRiderCount;
  const double ms_per_s = 1000.0 * kRiderCount;
  return {gains,
          {tau_ms[0] / ms_per_s, tau_ms[1] / ms_per_s, tau_ms[2] / ms_per_s, tau_ms[3] / ms_per_s}};
}

PdRider shifted_mean_rider(double sds) {
  PdRider rider = mean_rider();
  const PdRiderGains sd = wang_yi_liu_pooled_gain_sd();
  for (const auto member : kGainMembers) rider.gains.*member += sds * sd.*member;
  return rider;
}

bool same(const PdRiderGains& a, const PdRiderGains& b) {
  return a.kh0 == b.kh0 && a.kh1 == b.kh1 && a.kh2 == b.kh2 && a.kh3 == b.kh3 && a.kh4 == b.kh4 &&
         a.kb1 == b.kb1 && a.kb2 == b.kb2 && a.kb3 == b.kb3 && a.kb4 == b.kb4;
}
bool same(const PdRiderDelays& a, const PdRiderDelays& b) {
  return a.tau1 == b.tau1 && a.tau2 == b.tau2 && a.tau3 == b.tau3 && a.tau4 == b.tau4;
}

// Rows of the SDP state x = [delta, phi1, phi2, delta', phi1', phi2'] that give [W]'s signals.
Eigen::Matrix<double, 1, 6> signal(int angle_index, int minus_index = -1) {
  Eigen::Matrix<double, 1, 6> out = Eigen::Matrix<double, 1, 6>::Zero();
  out(angle_index) = 1.0;
  if (minus_index >= 0) out(minus_index) = -1.0;
  return out;
}

}  // namespace

PdRider wang_yi_liu_subject(RiderSubject subject) {
  switch (subject) {
    case RiderSubject::mean:
      return mean_rider();
    case RiderSubject::mean_minus_sd:
      return shifted_mean_rider(-1.0);
    case RiderSubject::mean_plus_sd:
      return shifted_mean_rider(+1.0);
    default:
      return measured_subject(row(subject));
  }
}

PdRiderGains wang_yi_liu_pooled_gain_sd() {
  const PdRiderGains mean = mean_rider().gains;
  PdRiderGains sd{};
  for (const auto member : kGainMembers) {
    double variance = 0.0;
    for (const SubjectRow& r : kSubjects) {
      const double spread = r.gains.*member - mean.*member;
      variance += (r.gains_sd.*member * r.gains_sd.*member + spread * spread) / kRiderCount;
    }
    sd.*member = std::sqrt(variance);
  }
  return sd;
}

std::optional<RiderSubject> matching_subject(const PdRider& rider) {
  for (int i = 0; to_string(static_cast<RiderSubject>(i)) != nullptr; ++i) {
    const auto subject = static_cast<RiderSubject>(i);
    const PdRider candidate = wang_yi_liu_subject(subject);
    if (same(candidate.gains, rider.gains) && same(candidate.delays, rider.delays)) return subject;
  }
  return std::nullopt;
}

std::array<PdFeedbackTerm, 5> pd_feedback_terms(const PdRider& rider, double rider_speed) {
  const Eigen::Matrix<double, 1, 6> phi_b = signal(1);
  const Eigen::Matrix<double, 1, 6> phi_h = signal(2, 1);
  const Eigen::Matrix<double, 1, 6> phi_b_rate = signal(4);
  const Eigen::Matrix<double, 1, 6> phi_h_rate = signal(5, 4);
  const PdRiderGains& k = rider.gains;
  const PdRiderDelays& tau = rider.delays;
  const double steer_scale = 1.0 / (rider_speed * rider_speed);
  std::array<PdFeedbackTerm, 5> terms;
  for (PdFeedbackTerm& term : terms) term.gain.setZero();
  // Row 0: the steering angle; row 1: the hip torque.
  terms[0].delay = 0.0;
  terms[0].gain.row(1) = k.kh0 * phi_h;
  terms[1].delay = tau.tau1;
  terms[1].gain.row(1) = k.kh1 * phi_b + k.kh3 * phi_h;
  terms[2].delay = tau.tau2;
  terms[2].gain.row(1) = k.kh2 * phi_b_rate + k.kh4 * phi_h_rate;
  terms[3].delay = tau.tau3;
  terms[3].gain.row(0) = steer_scale * (k.kb1 * phi_b + k.kb3 * phi_h);
  terms[4].delay = tau.tau4;
  terms[4].gain.row(0) = steer_scale * (k.kb2 * phi_b_rate + k.kb4 * phi_h_rate);
  return terms;
}

}  // namespace bikeofc::core
