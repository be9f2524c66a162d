// [W]'s PD rider linearised (pd_rider_linearisation.hpp; MODEL.md section 5).

#include "bikeofc/core/pd_rider_linearisation.hpp"

#include <vector>

#include "bikeofc/core/check.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "discretisation.hpp"
#include "linearisation.hpp"

namespace bikeofc::core {

PdRiderLinearModel pd_rider_linear_model(const PointSpec& spec) {
  throw_if_invalid(spec);
  BIKEOFC_CHECK(spec.controller.kind() == ControllerKind::pd_delay,
                "pd_rider_linear_model: the point's controller is not pd_delay");
  // The lean rows and columns of the SDP's linearisation; the steering angle's column
  // becomes the first input (it is imposed), the hip torque's column the second.
  const LinearStateSpace sdp = linearise(spec.model, spec.model.speed);
  constexpr std::array<int, 4> lean{1, 2, 4, 5};
  PdRiderLinearModel out;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out.A(i, j) = sdp.A(lean[i], lean[j]);
    out.B(i, 0) = sdp.A(lean[i], 0);
    out.B(i, 1) = sdp.B(lean[i], 1);
  }
  const auto terms = pd_feedback_terms(spec.controller.pd_rider().rider,
                                       spec.controller.speed_fraction * spec.model.speed);
  for (std::size_t t = 0; t < terms.size(); ++t) {
    for (int j = 0; j < 4; ++j) out.gains[t].col(j) = terms[t].gain.col(lean[j]);
    out.delays[t] = terms[t].delay;
  }
  return out;
}

Eigen::MatrixXd pd_rider_discrete_loop(const PointSpec& spec) {
  const PdRiderLinearModel model = pd_rider_linear_model(spec);
  const double h = spec.trial.control_interval();
  const DiscretisedSystem discrete = discretise(model.A, model.B, Eigen::MatrixXd::Zero(4, 4), h);
  // Each feedback path feeds one input (a row of its gain) with one scalar signal c X, so
  // its delay line needs that scalar only: n_i numbers rather than n_i lean states. This
  // keeps the matrix about a third smaller than (X_k, ..., X_{k-N}) (the eigenvalue solve,
  // cubic in the size, is what a stability map spends its time on).
  struct Channel {
    int input;                      // 0: steering angle, 1: hip torque
    Eigen::Matrix<double, 1, 4> c;  // the signal, c X
    int age;                        // its delay in intervals
    Eigen::Index offset;            // where its line starts (ages 1..age) in the state
  };
  std::vector<Channel> channels;
  Eigen::Index n = 4;
  for (std::size_t t = 0; t < model.delays.size(); ++t) {
    for (int input = 0; input < 2; ++input) {
      if (model.gains[t].row(input).isZero(0.0)) continue;
      const int age = delay_intervals(model.delays[t], h);
      channels.push_back({input, model.gains[t].row(input), age, n});
      n += age;
    }
  }
  Eigen::MatrixXd loop = Eigen::MatrixXd::Zero(n, n);
  loop.topLeftCorner(4, 4) = discrete.Ah;
  for (const Channel& channel : channels) {
    const Eigen::Vector4d b = discrete.Bh.col(channel.input);
    if (channel.age == 0) {
      loop.topLeftCorner(4, 4) += b * channel.c;  // X_{k+1} += b c X_k
      continue;
    }
    loop.block(0, channel.offset + channel.age - 1, 4, 1) +=
        b;                                            // the signal from age intervals ago
    loop.block(channel.offset, 0, 1, 4) = channel.c;  // the line's newest entry: c X_k
    for (int a = 2; a <= channel.age; ++a)
      loop(channel.offset + a - 1, channel.offset + a - 2) = 1.0;  // shift
  }
  return loop;
}

DelayEquation pd_rider_delay_equation(const PointSpec& spec) {
  const PdRiderLinearModel model = pd_rider_linear_model(spec);
  DelayEquation equation;
  equation.A0 = model.A;
  for (std::size_t t = 0; t < model.delays.size(); ++t) {
    const Eigen::MatrixXd path = model.B * model.gains[t];
    if (model.delays[t] > 0.0) {
      equation.terms.push_back({path, model.delays[t]});
    } else {
      equation.A0 += path;
    }
  }
  return equation;
}

CharacteristicRoots pd_rider_continuous_stability(const PointSpec& spec, int nodes) {
  return rightmost_roots(pd_rider_delay_equation(spec), nodes);
}

}  // namespace bikeofc::core
