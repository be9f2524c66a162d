// Rightmost roots of linear delay equations (characteristic_roots.hpp).

#include "bikeofc/core/characteristic_roots.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bikeofc/core/check.hpp"

namespace bikeofc::core {
namespace {

using Complex = std::complex<double>;
using ComplexMatrix = Eigen::MatrixXcd;

void check_equation(const DelayEquation& equation, int nodes) {
  const Eigen::Index d = equation.A0.rows();
  BIKEOFC_CHECK(d != 0 && equation.A0.cols() == d, "A0 must be square and non-empty");
  if (!equation.A0.allFinite()) throw std::invalid_argument("A0 has non-finite entries");
  for (const std::vector<DelayTerm>* list : {&equation.terms, &equation.neutral}) {
    for (const DelayTerm& term : *list) {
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
  }
  BIKEOFC_CHECK(nodes >= 2, "nodes must be at least 2");
}

// Delta(s) = s (I + sum_j B_j exp(-s sigma_j)) - A0 - sum_i A_i exp(-s tau_i) and its
// derivative I + sum_j (1 - s sigma_j) B_j exp(-s sigma_j) + sum_i tau_i A_i exp(-s tau_i).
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
  for (const DelayTerm& term : equation.neutral) {
    const Complex factor = std::exp(-s * term.delay);
    delta += (s * factor) * term.matrix.cast<Complex>();
    derivative += ((1.0 - s * term.delay) * factor) * term.matrix.cast<Complex>();
  }
}

// Smallest singular value of Delta(s) relative to the size of its terms: 0 at a root, about
// machine precision for a converged one.
double relative_residual(const DelayEquation& equation, Complex s, const ComplexMatrix& delta) {
  double scale = std::abs(s) + equation.A0.norm();
  for (const DelayTerm& term : equation.terms)
    scale += term.matrix.norm() * std::exp(-s.real() * term.delay);
  for (const DelayTerm& term : equation.neutral)
    scale += std::abs(s) * term.matrix.norm() * std::exp(-s.real() * term.delay);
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

// The smallest base delay sigma of which every delay is a whole multiple (to 1e-9
// relative), trying sigma_min / k for k = 1..16, with the companion matrix no larger than
// `max_size`; 0 if there is none.
double common_base_delay(const std::vector<const DelayTerm*>& terms, Eigen::Index d,
                         Eigen::Index max_size) {
  double shortest = terms.front()->delay, longest = shortest;
  for (const DelayTerm* term : terms) {
    shortest = std::min(shortest, term->delay);
    longest = std::max(longest, term->delay);
  }
  for (int k = 1; k <= 16; ++k) {
    const double base = shortest / k;
    if (std::llround(longest / base) * d > max_size) return 0.0;
    const bool whole = std::all_of(terms.begin(), terms.end(), [&](const DelayTerm* term) {
      const double multiple = term->delay / base;
      return std::abs(multiple - std::round(multiple)) <= 1e-9 * multiple;
    });
    if (whole) return base;
  }
  return 0.0;
}

}  // namespace

DifferenceOperatorStability difference_operator_stability(const DelayEquation& equation) {
  check_equation(equation, 2);
  DifferenceOperatorStability out;
  out.abscissa = -std::numeric_limits<double>::infinity();
  std::vector<const DelayTerm*> terms;
  for (const DelayTerm& term : equation.neutral) {
    if (!term.matrix.isZero(0.0)) terms.push_back(&term);
  }
  if (terms.empty()) return out;
  const Eigen::Index d = equation.A0.rows();
  const double base = common_base_delay(terms, d, 600);
  if (base > 0.0) {
    // x(t) = -sum_m C_m x(t - m sigma): with mu = exp(s sigma), det(mu^M I + C_1 mu^(M-1) + ...
    // + C_M) = 0, the eigenvalues of the block companion matrix [-C_1 ... -C_M; I 0].
    Eigen::Index M = 0;
    for (const DelayTerm* term : terms)
      M = std::max<Eigen::Index>(M, std::llround(term->delay / base));
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(M * d, M * d);
    for (const DelayTerm* term : terms) {
      const Eigen::Index m = std::llround(term->delay / base);
      companion.block(0, (m - 1) * d, d, d) -= term->matrix;
    }
    if (M > 1) companion.bottomLeftCorner((M - 1) * d, (M - 1) * d).setIdentity();
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
    if (solver.info() != Eigen::Success)
      throw std::runtime_error("eigenvalue iteration did not converge");
    out.check = DifferenceOperatorCheck::companion;
    out.base_delay = base;
    out.radius = solver.eigenvalues().cwiseAbs().maxCoeff();
    out.abscissa =
        out.radius > 0.0 ? std::log(out.radius) / base : -std::numeric_limits<double>::infinity();
  } else {
    out.check = DifferenceOperatorCheck::norm_bound;
    out.radius = 0.0;
    for (const DelayTerm* term : terms) {
      out.radius += Eigen::JacobiSVD<Eigen::MatrixXd>(term->matrix).singularValues()(0);
    }
    out.abscissa = std::numeric_limits<double>::quiet_NaN();
  }
  out.stable = out.radius < 1.0;
  return out;
}

CharacteristicRoots rightmost_roots(const DelayEquation& equation, int nodes, int count) {
  check_equation(equation, nodes);
  const Eigen::Index d = equation.A0.rows();
  double tau_max = 0.0;
  for (const DelayTerm& term : equation.terms) tau_max = std::max(tau_max, term.delay);
  for (const DelayTerm& term : equation.neutral) tau_max = std::max(tau_max, term.delay);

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
    // Row 0: the splicing condition phi'(0) = A0 phi(0) + sum_i A_i phi(-tau_i) - sum_j B_j
    // phi'(-sigma_j), with phi(-tau_i) by barycentric Lagrange interpolation on the nodes and
    // phi'(-sigma_j) as the interpolant of D phi (exact: the derivative of the collocation
    // polynomial has lower degree).
    const auto basis_at = [&](double delay) {
      const double point = 1.0 - 2.0 * delay / tau_max;  // -delay in x coordinates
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
      return basis;
    };
    generator.block(0, 0, d, d) += equation.A0;
    for (const DelayTerm& term : equation.terms) {
      const Eigen::VectorXd basis = basis_at(term.delay);
      for (int j = 0; j <= N; ++j) generator.block(0, j * d, d, d) += basis(j) * term.matrix;
    }
    for (const DelayTerm& term : equation.neutral) {
      const Eigen::VectorXd slope = D.transpose() * basis_at(term.delay);
      for (int j = 0; j <= N; ++j) generator.block(0, j * d, d, d) -= slope(j) * term.matrix;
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
  out.difference = difference_operator_stability(equation);
  out.stable = out.spectral_abscissa < 0.0 && out.difference.stable;
  ComplexMatrix delta, derivative;
  characteristic_matrix(equation, out.roots.front(), delta, derivative);
  out.residual = relative_residual(equation, out.roots.front(), delta);
  return out;
}

}  // namespace bikeofc::core
