// [W]'s delayed PD rider: subject tables and its feedback paths (MODEL.md section 5).

#include "bikeofc/core/pd_rider.hpp"

namespace bikeofc::core {
namespace {

// [W] Tables I and II: means of each subject's identified gains, and delays in ms.
struct SubjectRow {
  RiderSubject subject;
  PdRiderGains gains;
  double tau_ms[4];
};

constexpr SubjectRow kSubjects[] = {
    {RiderSubject::A,
     {-96.3, -66.2, -8.23, -139.0, -19.6, 10.15, 1.24, 0.90, 0.92},
     {163, 53, 200, 160}},
    {RiderSubject::B,
     {-97.7, -71.5, -7.13, -135.0, -13.0, 10.53, 1.13, 0.83, 1.18},
     {147, 47, 190, 150}},
    {RiderSubject::C,
     {-99.5, -74.6, -10.3, -111.0, -17.7, 9.13, 1.62, 1.33, 1.01},
     {140, 45, 190, 140}},
    {RiderSubject::D,
     {-81.0, -84.0, -4.2, -85.0, -11.7, 10.06, 1.07, 0.79, 1.00},
     {145, 40, 170, 120}},
    {RiderSubject::E,
     {-80.0, -81.9, -9.0, -75.7, -16.9, 10.10, 1.605, 1.30, 1.18},
     {135, 45, 130, 100}},
};

const SubjectRow& row(RiderSubject subject) {
  for (const SubjectRow& r : kSubjects) {
    if (r.subject == subject) return r;
  }
  return kSubjects[0];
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
  const SubjectRow& r = row(subject);
  return {r.gains,
          {r.tau_ms[0] / 1000.0, r.tau_ms[1] / 1000.0, r.tau_ms[2] / 1000.0, r.tau_ms[3] / 1000.0}};
}

std::optional<RiderSubject> matching_subject(const PdRider& rider) {
  for (const SubjectRow& r : kSubjects) {
    const PdRider candidate = wang_yi_liu_subject(r.subject);
    if (same(candidate.gains, rider.gains) && same(candidate.delays, rider.delays))
      return r.subject;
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
