// Linear stability of delayed closed loops (MODEL.md section 5; docs/DELAYS-DERIVATION.md).

#include "bikeofc/core/delay_stability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bikeofc/core/check.hpp"
#include "bikeofc/core/discretisation.hpp"
#include "bikeofc/core/linearisation.hpp"

namespace bikeofc::core {
namespace {

// The noise-free, linearised step of trial.cpp's loop on the augmented state (layout in the
// header). Kept line for line parallel to simulate() so that the matrix is the implemented
// loop's, [M]'s u_prev included.
struct LoopStep {
  StateMatrix plant_A;  // ZOH discretisation of the simulated plant's linearisation
  InputMatrix plant_B;
  const LqgDesign& d;
  bool predictor;   // KalmanForm::predictor
  bool predictive;  // DelayCompensation::predictive
  int n_m, n_s, n_c;

  Eigen::Index y_offset(int age) const { return 12 + 6 * (age - 1); }            // y_{k-age}
  Eigen::Index u_offset(int age) const { return 12 + 6 * n_s + 2 * (age - 1); }  // u_{k-age}
  Eigen::Index dimension() const { return 12 + 6 * n_s + 2 * n_c; }

  Eigen::VectorXd operator()(const Eigen::VectorXd& s) const {
    Eigen::VectorXd next(dimension());
    const StateVector x = s.segment<6>(0);
    StateVector xhat = s.segment<6>(6);
    auto command = [&](int age) -> Eigen::Vector2d { return s.segment<2>(u_offset(age)); };

    const StateVector y_now = x;  // C = I, no noise
    const StateVector y = n_s == 0 ? y_now : StateVector(s.segment<6>(y_offset(n_s)));
    const int total_delay = n_s + n_m;
    const int horizon = !predictive || total_delay == 0 ? 0
                        : predictor                     ? total_delay - 1
                                                        : total_delay;
    const Eigen::Vector2d model_input =
        predictive && total_delay > 0 ? command(horizon + 1) : command(1);
    if (predictor) {
      xhat = d.Ah * xhat + d.Bh * model_input + d.kalman_gain * (y - xhat);
    } else {
      const StateVector predicted = d.Ah * xhat + d.Bh * model_input;
      xhat = predicted + d.kalman_gain * (y - predicted);
    }
    StateVector estimate = xhat;
    for (int age = horizon; age >= 1; --age) estimate = d.Ah * estimate + d.Bh * command(age);
    const Eigen::Vector2d u = -d.lqr_gain * estimate;
    const Eigen::Vector2d applied = n_m == 0 ? u : command(n_m);

    next.segment<6>(0) = plant_A * x + plant_B * applied;
    next.segment<6>(6) = xhat;
    if (n_s > 0) {
      next.segment<6>(y_offset(1)) = y_now;
      for (int age = 2; age <= n_s; ++age)
        next.segment<6>(y_offset(age)) = s.segment<6>(y_offset(age - 1));
    }
    next.segment<2>(u_offset(1)) = u;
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
  const ControllerSpec& controller = spec.controller;
  const int n_m = delay_intervals(controller.motor_delay, h);
  const int n_s = delay_intervals(controller.sensory_delay, h);
  const bool predictive = controller.delay_compensation == DelayCompensation::predictive;
  const int n_c = predictive ? n_s + n_m + 1 : std::max(n_m, 1);
  const LoopStep step{
      discrete.Ah, discrete.Bh, design, controller.kalman_form == KalmanForm::predictor,
      predictive,  n_m,         n_s,    n_c};
  // The map is linear, so its matrix is its action on the unit vectors.
  const Eigen::Index n = step.dimension();
  DelayedLoop loop{Eigen::MatrixXd(n, n), n_m, n_s, n_c};
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    unit(j) = 1.0;
    loop.matrix.col(j) = step(unit);
    unit(j) = 0.0;
  }
  return loop;
}

namespace {

// Parlett-Reinsch balancing (as LAPACK's dgebal, without permutations): a diagonal similarity
// by powers of 2 that equalises row and column norms. Eigen's EigenSolver does not balance;
// the delay lines of a predictive loop make the matrix strongly graded (A_h^T with T up to
// 200), and without balancing the eigenvalues of its nilpotent delay-line part are computed
// far from 0.
Eigen::MatrixXd balanced(Eigen::MatrixXd a) {
  const Eigen::Index n = a.rows();
  constexpr double radix = 2.0;
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double c = a.col(i).cwiseAbs().sum() - std::abs(a(i, i));
      const double r = a.row(i).cwiseAbs().sum() - std::abs(a(i, i));
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0, cc = c;
      const double s = c + r;
      double g = r / radix;
      while (cc < g) {
        f *= radix;
        cc *= radix * radix;
      }
      g = r * radix;
      while (cc >= g) {
        f /= radix;
        cc /= radix * radix;
      }
      if ((c * f + r / f) < 0.95 * s) {
        converged = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
  return a;
}

}  // namespace

double spectral_radius(const Eigen::MatrixXd& matrix) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(balanced(matrix), false);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("eigenvalue iteration did not converge");
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

PdRiderLinearModel pd_rider_linear_model(const PointSpec& spec) {
  throw_if_invalid(spec);
  BIKEOFC_CHECK(spec.controller.kind == ControllerKind::pd_delay,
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
  const auto terms =
      pd_feedback_terms(spec.controller.rider, spec.controller.speed_fraction * spec.model.speed);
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

DiscreteStability discrete_stability(const PointSpec& spec) {
  throw_if_invalid(spec);
  if (spec.controller.kind == ControllerKind::pd_delay) {
    const Eigen::MatrixXd loop = pd_rider_discrete_loop(spec);
    const double radius = spectral_radius(loop);
    const double h = spec.trial.control_interval();
    return {radius, radius < 1.0, 0, 0, h, static_cast<int>(loop.rows())};
  }
  const LqgDesign design = design_lqg(spec);
  const DelayedLoop loop = delayed_closed_loop(spec, design);
  const double radius = spectral_radius(loop.matrix);
  return {radius,
          radius < 1.0,
          loop.motor_intervals,
          loop.sensory_intervals,
          spec.trial.control_interval(),
          static_cast<int>(loop.matrix.rows())};
}

// ---------------------------------------------------------------------------------------

namespace {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::MatrixXcd;

void check_equation(const DelayEquation& equation, int nodes) {
  const Eigen::Index d = equation.A0.rows();
  BIKEOFC_CHECK(d != 0 && equation.A0.cols() == d, "A0 must be square and non-empty");
  if (!equation.A0.allFinite()) throw std::invalid_argument("A0 has non-finite entries");
  for (const DelayTerm& term : equation.terms) {
    BIKEOFC_CHECK(term.matrix.rows() == d && term.matrix.cols() == d,
                  "every delayed term's matrix must have the size of A0");
    if (!term.matrix.allFinite())
      throw std::invalid_argument("a delayed term's matrix has non-finite entries");
    if (!(std::isfinite(term.delay) && term.delay > 0)) {
      std::ostringstream message;
      message << "delay = " << term.delay << ": must be a finite positive number";
      throw std::invalid_argument(message.str());
    }
  }
  BIKEOFC_CHECK(nodes >= 2, "nodes must be at least 2");
}

// Delta(s) = s I - A0 - sum_i A_i exp(-s tau_i) and its derivative I + sum_i tau_i A_i exp(-s
// tau_i).
void characteristic_matrix(const DelayEquation& equation, Complex s, ComplexMatrix& delta,
                           ComplexMatrix& derivative) {
  const Eigen::Index d = equation.A0.rows();
  delta = s * ComplexMatrix::Identity(d, d) - equation.A0.cast<Complex>();
  derivative = ComplexMatrix::Identity(d, d);
  for (const DelayTerm& term : equation.terms) {
    const Complex factor = std::exp(-s * term.delay);
    delta -= factor * term.matrix.cast<Complex>();
    derivative += (term.delay * factor) * term.matrix.cast<Complex>();
  }
}

// Smallest singular value of Delta(s) relative to the size of its terms: 0 at a root, about
// machine precision for a converged one.
double relative_residual(const DelayEquation& equation, Complex s, const ComplexMatrix& delta) {
  double scale = std::abs(s) + equation.A0.norm();
  for (const DelayTerm& term : equation.terms)
    scale += term.matrix.norm() * std::exp(-s.real() * term.delay);
  const Eigen::JacobiSVD<ComplexMatrix> svd(delta);
  return svd.singularValues().minCoeff() / std::max(scale, 1e-300);
}

// Newton on det Delta(s) = 0: d/ds log det Delta = trace(Delta^-1 Delta'). Returns false if
// it does not converge (a spurious eigenvalue of the discretisation far from any root).
bool newton_refine(const DelayEquation& equation, Complex& s) {
  ComplexMatrix delta, derivative;
  for (int iteration = 0; iteration < 60; ++iteration) {
    characteristic_matrix(equation, s, delta, derivative);
    const Eigen::PartialPivLU<ComplexMatrix> lu(delta);
    const Complex trace = lu.solve(derivative).trace();
    if (!std::isfinite(trace.real()) || !std::isfinite(trace.imag()) || std::abs(trace) == 0.0) {
      return std::isfinite(s.real());  // singular Delta: s is a root to working precision
    }
    const Complex step = 1.0 / trace;
    s -= step;
    if (!std::isfinite(s.real()) || !std::isfinite(s.imag())) return false;
    if (std::abs(step) <= 1e-14 * (1.0 + std::abs(s))) return true;
  }
  return false;
}

}  // namespace

CharacteristicRoots rightmost_roots(const DelayEquation& equation, int nodes, int count) {
  check_equation(equation, nodes);
  const Eigen::Index d = equation.A0.rows();
  double tau_max = 0.0;
  for (const DelayTerm& term : equation.terms) tau_max = std::max(tau_max, term.delay);

  Eigen::MatrixXd generator;
  const int N = nodes;
  if (tau_max == 0.0) {
    generator = equation.A0;  // an ODE: its eigenvalues are the roots
  } else {
    // Chebyshev extremal nodes x_j = cos(pi j / N) on [-1, 1], mapped to theta = tau_max (x - 1) /
    // 2, so theta_0 = 0 and theta_N = -tau_max; differentiation matrix as in Trefethen's cheb.m.
    Eigen::VectorXd x(N + 1), c(N + 1), weight(N + 1);
    for (int j = 0; j <= N; ++j) {
      x(j) = std::cos(std::numbers::pi * j / N);
      c(j) = (j == 0 || j == N ? 2.0 : 1.0) * (j % 2 == 0 ? 1.0 : -1.0);
      weight(j) = (j % 2 == 0 ? 1.0 : -1.0) * (j == 0 || j == N ? 0.5 : 1.0);  // barycentric
    }
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(N + 1, N + 1);
    for (int i = 0; i <= N; ++i) {
      for (int j = 0; j <= N; ++j) {
        if (i != j) D(i, j) = c(i) / c(j) / (x(i) - x(j));
      }
      D(i, i) = -D.row(i).sum();
    }
    D *= 2.0 / tau_max;  // d/dtheta

    generator = Eigen::MatrixXd::Zero(d * (N + 1), d * (N + 1));
    // Rows 1..N: phi'(theta_j), the generator's action away from 0.
    for (int i = 1; i <= N; ++i) {
      for (int j = 0; j <= N; ++j) {
        generator.block(i * d, j * d, d, d) = D(i, j) * Eigen::MatrixXd::Identity(d, d);
      }
    }
    // Row 0: the splicing condition phi'(0) = A0 phi(0) + sum_i A_i phi(-tau_i), with
    // phi(-tau_i) by barycentric Lagrange interpolation on the nodes.
    generator.block(0, 0, d, d) += equation.A0;
    for (const DelayTerm& term : equation.terms) {
      const double point = 1.0 - 2.0 * term.delay / tau_max;  // -tau_i in x coordinates
      Eigen::VectorXd basis = Eigen::VectorXd::Zero(N + 1);
      int exact = -1;
      for (int j = 0; j <= N; ++j) {
        if (std::abs(point - x(j)) < 1e-15) exact = j;
      }
      if (exact >= 0) {
        basis(exact) = 1.0;
      } else {
        for (int j = 0; j <= N; ++j) basis(j) = weight(j) / (point - x(j));
        basis /= basis.sum();
      }
      for (int j = 0; j <= N; ++j) generator.block(0, j * d, d, d) += basis(j) * term.matrix;
    }
  }

  const Eigen::EigenSolver<Eigen::MatrixXd> solver(generator, false);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("eigenvalue iteration did not converge");
  std::vector<Complex> eigenvalues(solver.eigenvalues().begin(), solver.eigenvalues().end());
  std::sort(eigenvalues.begin(), eigenvalues.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });

  CharacteristicRoots out;
  const std::size_t candidates =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(count, 1)), eigenvalues.size());
  for (std::size_t i = 0; i < candidates; ++i) {
    Complex s = eigenvalues[i];
    if (tau_max > 0.0 && !newton_refine(equation, s)) continue;
    const bool duplicate = std::any_of(out.roots.begin(), out.roots.end(), [&](Complex r) {
      return std::abs(r - s) <= 1e-8 * (1.0 + std::abs(s));
    });
    if (!duplicate) out.roots.push_back(s);
  }
  if (out.roots.empty())
    out.roots.assign(eigenvalues.begin(), eigenvalues.begin() + static_cast<long>(candidates));
  std::sort(out.roots.begin(), out.roots.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  out.spectral_abscissa = out.roots.front().real();
  out.stable = out.spectral_abscissa < 0.0;
  ComplexMatrix delta, derivative;
  characteristic_matrix(equation, out.roots.front(), delta, derivative);
  out.residual = relative_residual(equation, out.roots.front(), delta);
  return out;
}

PointStability point_stability(const PointSpec& spec) {
  PointStability out;
  out.sampled = discrete_stability(spec);
  if (spec.controller.kind == ControllerKind::pd_delay) {
    const CharacteristicRoots roots = pd_rider_continuous_stability(spec);
    out.continuous =
        ContinuousStability{.spectral_abscissa = roots.spectral_abscissa,
                            .rightmost_frequency = std::abs(roots.roots.front().imag()),
                            .stable = roots.stable,
                            .residual = roots.residual};
  }
  return out;
}

}  // namespace bikeofc::core
