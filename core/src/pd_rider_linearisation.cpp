// [W]'s PD rider linearised (pd_rider_linearisation.hpp; MODEL.md section 5).

#include "bikeofc/core/pd_rider_linearisation.hpp"

#include "bikeofc/core/bikebot_rider_linearisation.hpp"
#include "bikeofc/core/check.hpp"
#include "bikeofc/core/pd_rider.hpp"
#include "discretisation.hpp"
#include "linearisation.hpp"
#include "pd_sampled_loop.hpp"

namespace bikeofc::core {

PdRiderLinearModel pd_rider_linear_model(const PointSpec& spec) {
  throw_if_invalid(spec);
  BIKEOFC_CHECK(spec.controller.kind() == ControllerKind::pd_delay,
                "pd_rider_linear_model: the point's controller is not pd_delay");
  BIKEOFC_CHECK(spec.model.kind == ModelKind::sdp,
                "pd_rider_linear_model: the SDP's (bikebot_rider_linear_model the bikebot's)");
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
  const auto terms = pd_feedback_terms(spec.controller.pd_rider().delayed_rider(),
                                       spec.controller.speed_fraction * spec.model.speed);
  for (std::size_t t = 0; t < terms.size(); ++t) {
    for (int j = 0; j < 4; ++j) out.gains[t].col(j) = terms[t].gain.col(lean[j]);
    out.delays[t] = terms[t].delay;
  }
  return out;
}

Eigen::MatrixXd pd_rider_discrete_loop(const PointSpec& spec) {
  if (spec.model.kind == ModelKind::bikebot) return bikebot_rider_discrete_loop(spec);
  const PdRiderLinearModel model = pd_rider_linear_model(spec);
  const double h = spec.trial.control_interval();
  const DiscretisedSystem discrete = discretise(model.A, model.B, Eigen::MatrixXd::Zero(4, 4), h);
  return pd_sampled_loop({discrete.Ah, discrete.Bh}, model.gains, model.delays, h);
}

DelayEquation pd_rider_delay_equation(const PointSpec& spec) {
  if (spec.model.kind == ModelKind::bikebot) return bikebot_rider_delay_equation(spec);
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
