// The OFC's delayed closed loop as one matrix (ofc_loop_matrix.hpp; docs/DELAYS-DERIVATION.md).

#include "ofc_loop_matrix.hpp"

#include <algorithm>

#include "discretisation.hpp"
#include "linearisation.hpp"
#include "ofc_controller_step.hpp"

namespace bikeofc::core {
namespace {

// One interval of trial.cpp's OFC loop on the augmented state (layout in the header), noise
// removed and the plant linearised. The controller is the trial's own step
// (ofc_controller_step, at width 1), so the matrix is the implemented loop's, [M]'s u_prev
// included.
struct LoopStep {
  StateMatrix plant_A;  // ZOH discretisation of the simulated plant's linearisation
  InputMatrix plant_B;
  LaneLqg<double> d;
  OfcTiming timing;
  int n_c;  // command slots

  Eigen::Index y_offset(int age) const { return 12 + 6 * (age - 1); }  // y_{k-age}
  Eigen::Index u_offset(int age) const {                               // u_{k-age}
    return 12 + 6 * timing.sensory + 2 * (age - 1);
  }
  Eigen::Index dimension() const { return 12 + 6 * timing.sensory + 2 * n_c; }

  Eigen::VectorXd operator()(const Eigen::VectorXd& s) const {
    const int n_s = timing.sensory, n_m = timing.motor;
    Eigen::VectorXd next(dimension());
    const StateVector x = s.segment<6>(0);
    const auto state_at = [&s](Eigen::Index offset) {
      LaneState<double> v;
      for (int i = 0; i < 6; ++i) v[static_cast<std::size_t>(i)] = s(offset + i);
      return v;
    };
    const auto command = [&](int age) -> LaneInput<double> {
      return {s(u_offset(age)), s(u_offset(age) + 1)};
    };

    const LaneState<double> y_now = state_at(0);  // C = I, no noise
    const LaneState<double> y = n_s == 0 ? y_now : state_at(y_offset(n_s));
    LaneState<double> xhat = state_at(6), estimate;
    const LaneInput<double> u = ofc_controller_step(d, timing, xhat, y, command, estimate);
    const LaneInput<double> applied_lanes = n_m == 0 ? u : command(n_m);
    const Eigen::Vector2d applied(applied_lanes[0], applied_lanes[1]);

    next.segment<6>(0) = plant_A * x + plant_B * applied;
    for (int i = 0; i < 6; ++i) next(6 + i) = xhat[static_cast<std::size_t>(i)];
    if (n_s > 0) {
      next.segment<6>(y_offset(1)) = x;
      for (int age = 2; age <= n_s; ++age)
        next.segment<6>(y_offset(age)) = s.segment<6>(y_offset(age - 1));
    }
    next.segment<2>(u_offset(1)) = Eigen::Vector2d(u[0], u[1]);
    for (int age = 2; age <= n_c; ++age)
      next.segment<2>(u_offset(age)) = s.segment<2>(u_offset(age - 1));
    return next;
  }
};

}  // namespace

DelayedLoop delayed_closed_loop(const PointSpec& spec, const LqgDesign& design) {
  throw_if_invalid(spec);
  const double h = spec.trial.control_interval();
  const LinearStateSpace plant = linearise(spec.model, spec.model.speed);
  const DiscretisedSystem discrete = discretise(plant.A, plant.B, Eigen::MatrixXd::Zero(6, 6), h);
  const OfcTiming timing = ofc_timing(spec.controller.ofc(), h);
  // The commands the step reads: u_{k-1} and u_{k-n_m} (naive), or all of u_{k-1} ..
  // u_{k-n_s-n_m-1} (predictive).
  const int n_c = timing.predictive ? timing.sensory + timing.motor + 1 : std::max(timing.motor, 1);
  const LoopStep step{discrete.Ah, discrete.Bh, LaneLqg<double>(design), timing, n_c};
  // The map is linear, so its matrix is its action on the unit vectors.
  const Eigen::Index n = step.dimension();
  DelayedLoop loop{Eigen::MatrixXd(n, n), timing.motor, timing.sensory, n_c};
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    unit(j) = 1.0;
    loop.matrix.col(j) = step(unit);
    unit(j) = 0.0;
  }
  return loop;
}

}  // namespace bikeofc::core
