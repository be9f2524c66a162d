#pragma once
// Linear stability of delayed closed loops without simulation (MODEL.md section 5):
// (a) the discrete OFC loop of the trial with its delay lines, as one finite linear system;
// (b) continuous-time delay equations x'(t) = A0 x(t) + sum_i A_i x(t - tau_i), by the
//     rightmost roots of their characteristic quasi-polynomial.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <optional>
#include <vector>

#include "bikeofc/core/lqg_design.hpp"
#include "bikeofc/core/point_spec.hpp"
#include "bikeofc/core/record_fields.hpp"

namespace bikeofc::core {

// ---------------------------------------------------------------------------------------
// (a) The discrete closed loop of run_trial, linearised, noise-free.

/// The augmented state s_k at the start of control interval k, in this order:
///   x_k (6, the plant), xhat (6, the estimator state after interval k-1),
///   y_{k-1}, ..., y_{k-n_s} (6 n_s, measurements on their way to the estimator),
///   u_{k-1}, ..., u_{k-n_c} (2 n_c, issued commands: in flight or needed by the predictor),
/// with n_c = max(n_m, 1) for naive OFC and n_s + n_m + 1 for predictive OFC. The plant is
/// the linearisation of the simulated plant at its own speed, discretised over h (ZOH); the
/// controller is the design of `design` (internal model at the model speed).
struct DelayedLoop {
  Eigen::MatrixXd matrix;  // s_{k+1} = matrix s_k
  int motor_intervals;     // n_m = delay_intervals(motor_delay, h)
  int sensory_intervals;   // n_s
  int command_slots;       // n_c
};

/// The exact one-interval map of the implemented loop (trial.cpp with noise removed and the
/// plant linearised), built column by column from that map.
/// @throws std::invalid_argument if validate(spec) fails.
DelayedLoop delayed_closed_loop(const PointSpec& spec, const LqgDesign& design);

struct DiscreteStability {
  double spectral_radius;  // largest |eigenvalue| of DelayedLoop::matrix
  bool stable;             // spectral_radius < 1
  int motor_intervals;
  int sensory_intervals;
  double control_interval;  // h [s]
  int dimension;            // size of the augmented state
};

/// Designs the controller of `spec` and analyses its delayed closed loop (for a pd_delay
/// point: the sampled PD loop, pd_rider_discrete_loop).
/// @throws std::invalid_argument if validate(spec) fails; std::runtime_error if a DARE fails.
DiscreteStability discrete_stability(const PointSpec& spec);

/// Spectral radius of a square matrix (Eigen's real Schur based EigenSolver).
double spectral_radius(const Eigen::MatrixXd& matrix);

// ---------------------------------------------------------------------------------------
// (b) Continuous-time linear delay equations.

/// x'(t) = A0 x(t) + sum_i terms[i].matrix x(t - terms[i].delay), delays > 0.
struct DelayTerm {
  Eigen::MatrixXd matrix;
  double delay;  // [s]
};
struct DelayEquation {
  Eigen::MatrixXd A0;
  std::vector<DelayTerm> terms;
};

struct CharacteristicRoots {
  /// Rightmost roots, refined by Newton, by decreasing real part (complex pairs both kept).
  std::vector<std::complex<double>> roots;
  double spectral_abscissa;  // max real part of `roots` (the rightmost root's)
  bool stable;               // spectral_abscissa < 0
  /// Smallest singular value of Delta(s) at the rightmost root, relative to |s| + |A0| +
  /// sum_i |A_i| |exp(-s tau_i)| (Frobenius norms): about machine precision when converged.
  double residual;
};

/// Rightmost characteristic roots of `equation`: the eigenvalues of the Chebyshev
/// collocation of the infinitesimal generator on [-tau_max, 0] with `nodes` + 1 nodes
/// (Breda, Maset and Vermiglio 2005), the `count` rightmost of them each refined by Newton
/// on det Delta(s) = 0, Delta(s) = s I - A0 - sum_i A_i exp(-s tau_i), with the step
/// 1 / trace(Delta(s)^-1 Delta'(s)) (Jacobi's formula), which needs no determinant.
/// @throws std::invalid_argument for mismatched sizes, a delay <= 0 or not finite, nodes < 2.
CharacteristicRoots rightmost_roots(const DelayEquation& equation, int nodes = 40, int count = 8);

// ---------------------------------------------------------------------------------------
// (c) [W]'s PD rider, in both forms.

/// [W]'s PD rider on the SDP with the steering angle imposed, linearised at upright: the
/// lean state X = (phi1, phi2, phi1', phi2') with X' = A X + B [delta, T_phi], and the rider's
/// feedback paths u(t) = sum_i gains[i] X(t - delays[i]) (pd_feedback_terms restricted to X).
struct PdRiderLinearModel {
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 2> B;
  std::array<Eigen::Matrix<double, 2, 4>, 5> gains;
  std::array<double, 5> delays;  // [s]
};
/// @throws std::invalid_argument if validate(spec) fails or spec is not a pd_delay point.
PdRiderLinearModel pd_rider_linear_model(const PointSpec& spec);

/// The sampled PD loop of run_trial (laws evaluated every h on measurements n_i = round(tau_i
/// / h) intervals old, held over the interval), linearised and noise-free. State: X_k, then
/// for each feedback path with n_i > 0 and each input it drives (in pd_feedback_terms order,
/// steering before hip), the scalar signal c X of that path at ages 1..n_i (c the path's
/// gain row restricted to X).
Eigen::MatrixXd pd_rider_discrete_loop(const PointSpec& spec);

/// The continuous-time PD loop with [W]'s delays as they are (not rounded):
/// X'(t) = (A + B G_0) X(t) + sum_{i: tau_i > 0} B G_i X(t - tau_i).
DelayEquation pd_rider_delay_equation(const PointSpec& spec);

/// Rightmost roots of pd_rider_delay_equation(spec). `nodes` as for rightmost_roots: 24 is
/// enough for [W]'s delays (tests compare with 60).
CharacteristicRoots pd_rider_continuous_stability(const PointSpec& spec, int nodes = 24);

// ---------------------------------------------------------------------------------------
// What a stability experiment ("kind": "stability") computes at each sweep point.

/// The PD rider's continuous-time loop with the delays as given: its rightmost root.
struct ContinuousStability {
  double spectral_abscissa = 0.0;
  double rightmost_frequency = 0.0;
  bool stable = false;
  double residual = 0.0;
};

struct PointStability {
  DiscreteStability sampled;                      // the discrete loop that run_trial simulates
  std::optional<ContinuousStability> continuous;  // the PD rider only
};

/// The reported fields of DiscreteStability (motor_intervals and sensory_intervals follow
/// from the point and are not reported), and of ContinuousStability; as for
/// BIKEOFC_TRIAL_RESULT_FIELDS, X applies to (member, name, unit, help) and the IDL
/// SampledStability and ContinuousStability have a member of each name.
#define BIKEOFC_SAMPLED_STABILITY_FIELDS(X)                           \
  X(spectral_radius, "spectral_radius", "",                           \
    "largest |eigenvalue| of the sampled closed loop with "           \
    "its delay lines (delays in whole control intervals)")            \
  X(stable, "stable", "", "spectral_radius < 1")                      \
  X(dimension, "dimension", "", "size of the loop's augmented state") \
  X(control_interval, "control_interval", "s", "the control interval h")
#define BIKEOFC_CONTINUOUS_STABILITY_FIELDS(X)                                                     \
  X(spectral_abscissa, "spectral_abscissa", "1/s",                                                 \
    "real part of the rightmost characteristic root")                                              \
  X(rightmost_frequency, "rightmost_frequency", "rad/s", "|imaginary part| of the rightmost root") \
  X(stable, "continuous_stable", "", "spectral_abscissa < 0")                                      \
  X(residual, "residual", "",                                                                      \
    "relative residual of the characteristic matrix at the rightmost root")

template <>
struct RecordFields<DiscreteStability> {
  using Record = DiscreteStability;
  static constexpr std::tuple fields{BIKEOFC_SAMPLED_STABILITY_FIELDS(BIKEOFC_RECORD_FIELD)};
};
template <>
struct RecordFields<ContinuousStability> {
  using Record = ContinuousStability;
  static constexpr std::tuple fields{BIKEOFC_CONTINUOUS_STABILITY_FIELDS(BIKEOFC_RECORD_FIELD)};
};
static_assert(field_count<ContinuousStability> == member_count<ContinuousStability>(),
              "every member of ContinuousStability is listed");

/// discrete_stability(spec), plus pd_rider_continuous_stability(spec) for a pd_delay point.
/// @throws as those do.
PointStability point_stability(const PointSpec& spec);

}  // namespace bikeofc::core
