// [MP] J. P. Meijaard, J. M. Papadopoulos, A. Ruina, A. L. Schwab, "Linearized dynamics
// equations for the balance and steer of a bicycle: a benchmark and review", Proc. R. Soc. A
// 463:1955-1982 (2007). The coefficient matrices are those of [MP] Appendix A, which
// builds them in steps from the 25 design parameters of [MP] Table 1; the comments below
// name the step (quantity) of Appendix A that each line implements, in the paper's order.

#include "bikeofc/core/meijaard_benchmark.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace bikeofc::core {

namespace {

// Eigenvalues with |imag| at or below this are treated as real. benchmark_eigenvalues gives
// exactly zero imaginary parts for real eigenvalues (1x1 Schur blocks); the tolerance only
// guards against a 2x2 block that is numerically on the edge of splitting into two real roots.
constexpr double kRealEigenvalueImagTolerance = 1e-10;

// The speed scan of self_stability_speeds: (0, kMaxScanSpeed] in steps of kScanStep, then
// bisection of each bracket until it is narrower than kBisectionWidth.
constexpr double kMaxScanSpeed = 20.0;
constexpr double kScanStep = 1e-3;
constexpr double kBisectionWidth = 1e-10;

std::string format_value(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

void require_finite(const char* name, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("BenchmarkDesignParameters.") + name + " = " +
                                format_value(value) + ": must be finite");
  }
}

void require_positive(const char* name, double value) {
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string("BenchmarkDesignParameters.") + name + " = " +
                                format_value(value) + ": must be > 0");
  }
}

// All user-facing checks of the design parameters in one place. Positivity is required of
// the quantities [MP] Appendix A divides by (total and front-assembly mass, the wheel radii,
// the wheelbase) and of every mass, since a massless body makes the model meaningless.
void validate(const BenchmarkDesignParameters& p) {
  const std::pair<const char*, double> all_fields[] = {
      {"w", p.w},       {"c", p.c},       {"lambda", p.lambda}, {"g", p.g},       {"rR", p.rR},
      {"mR", p.mR},     {"IRxx", p.IRxx}, {"IRyy", p.IRyy},     {"xB", p.xB},     {"zB", p.zB},
      {"mB", p.mB},     {"IBxx", p.IBxx}, {"IByy", p.IByy},     {"IBzz", p.IBzz}, {"IBxz", p.IBxz},
      {"xH", p.xH},     {"zH", p.zH},     {"mH", p.mH},         {"IHxx", p.IHxx}, {"IHyy", p.IHyy},
      {"IHzz", p.IHzz}, {"IHxz", p.IHxz}, {"rF", p.rF},         {"mF", p.mF},     {"IFxx", p.IFxx},
      {"IFyy", p.IFyy}};
  for (const auto& [name, value] : all_fields) require_finite(name, value);
  require_positive("mR", p.mR);
  require_positive("mB", p.mB);
  require_positive("mH", p.mH);
  require_positive("mF", p.mF);
  require_positive("w", p.w);
  require_positive("rR", p.rR);
  require_positive("rF", p.rF);
}

// State matrix of the first-order form x' = A x, x = [phi, delta, phi', delta'], of
// M q'' + v C1 q' + (g K0 + v^2 K2) q = 0 ([MP]'s equations of motion with f = 0).
Eigen::Matrix4d state_matrix(const BenchmarkMatrices& m, double g, double v) {
  const Eigen::Matrix2d stiffness = g * m.K0 + v * v * m.K2;
  const Eigen::Matrix2d damping = v * m.C1;
  // M is the (symmetric positive definite) mass matrix of a physical bicycle; an LU solve
  // is used rather than an explicit inverse only for accuracy.
  const Eigen::PartialPivLU<Eigen::Matrix2d> mass_lu(m.M);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity();
  a.bottomLeftCorner<2, 2>() = -mass_lu.solve(stiffness);
  a.bottomRightCorner<2, 2>() = -mass_lu.solve(damping);
  return a;
}

// Similar upper Hessenberg form Q^T a Q by Householder reflections (Golub & Van Loan,
// Matrix Computations, Householder reduction to Hessenberg form). Done here rather than by
// Eigen::EigenSolver because Eigen 3.4's HessenbergDecomposition instantiates the blocked
// Householder code, which GCC 12 flags with a false -Wmaybe-uninitialized at -O2; the eigenvalues
// need no Q.
Eigen::Matrix4d upper_hessenberg(Eigen::Matrix4d a) {
  for (int k = 0; k < 2; ++k) {
    // Reflect a(k+1:4, k) onto a multiple of e_1.
    Eigen::Vector4d u = Eigen::Vector4d::Zero();
    for (int i = k + 1; i < 4; ++i) u(i) = a(i, k);
    const double norm = u.norm();
    if (norm == 0.0) continue;                  // column already reduced
    u(k + 1) += std::copysign(norm, u(k + 1));  // sign chosen to avoid cancellation
    const double u_norm_squared = u.squaredNorm();
    // a <- (I - 2 u u^T / u^T u) a (I - 2 u u^T / u^T u)
    const Eigen::RowVector4d left = (2.0 / u_norm_squared) * (u.transpose() * a);
    a -= u * left;
    const Eigen::Vector4d right = (2.0 / u_norm_squared) * (a * u);
    a -= right * u.transpose();
    for (int i = k + 2; i < 4; ++i) a(i, k) = 0.0;  // exact zeros below the subdiagonal
  }
  return a;
}

// Largest real part among the oscillatory (complex) eigenvalues at speed v, or nothing if
// all four are real (below the bifurcation speed, where the weave mode does not exist yet).
std::optional<double> max_oscillatory_real_part(const BenchmarkMatrices& m, double g, double v) {
  std::optional<double> result;
  for (const std::complex<double>& lambda : benchmark_eigenvalues(m, g, v)) {
    if (std::abs(lambda.imag()) > kRealEigenvalueImagTolerance) {
      result = result ? std::max(*result, lambda.real()) : lambda.real();
    }
  }
  return result;
}

// Largest real eigenvalue at speed v, or nothing if none is real.
std::optional<double> max_real_eigenvalue(const BenchmarkMatrices& m, double g, double v) {
  std::optional<double> result;
  for (const std::complex<double>& lambda : benchmark_eigenvalues(m, g, v)) {
    if (std::abs(lambda.imag()) <= kRealEigenvalueImagTolerance) {
      result = result ? std::max(*result, lambda.real()) : lambda.real();
    }
  }
  return result;
}

// Finds the first speed after `start` at which `criterion` changes sign in the direction
// given (`to_negative`: from > 0 to <= 0; otherwise from < 0 to >= 0), scanning at kScanStep
// and bisecting the bracket. Speeds at which the criterion does not exist (no eigenvalue of
// the kind asked for) break the bracket, so a crossing is only accepted between two speeds
// where the same mode is present.
std::optional<double> find_crossing(const BenchmarkMatrices& m, double g, double start,
                                    bool to_negative,
                                    std::optional<double> (*criterion)(const BenchmarkMatrices&,
                                                                       double, double)) {
  const auto on_start_side = [to_negative](double value) {
    return to_negative ? value > 0.0 : value < 0.0;
  };
  const int steps = static_cast<int>(std::ceil((kMaxScanSpeed - start) / kScanStep));
  double previous_speed = start;
  std::optional<double> previous = criterion(m, g, previous_speed);
  for (int i = 1; i <= steps; ++i) {
    // Computed from the index, not accumulated, so the scan grid carries no rounding drift.
    const double speed = std::min(start + i * kScanStep, kMaxScanSpeed);
    const std::optional<double> current = criterion(m, g, speed);
    if (previous && current && on_start_side(*previous) && !on_start_side(*current)) {
      double low = previous_speed;
      double high = speed;
      while (high - low > kBisectionWidth) {
        const double middle = 0.5 * (low + high);
        const std::optional<double> value = criterion(m, g, middle);
        // The mode vanishing inside one scan step means two real roots merge right at the
        // crossing; the speed is then not a clean zero crossing and cannot be reported to
        // the promised 1e-9 m/s.
        if (!value) {
          throw std::runtime_error(
              "self_stability_speeds: the eigenvalue mode changes type inside the bracket [" +
              format_value(previous_speed) + ", " + format_value(speed) + "] m/s");
        }
        (on_start_side(*value) ? low : high) = middle;
      }
      return 0.5 * (low + high);
    }
    previous_speed = speed;
    previous = current;
  }
  return std::nullopt;
}

}  // namespace

BenchmarkDesignParameters BenchmarkDesignParameters::meijaard2007() {
  // [MP] Table 1. lambda = pi/10 rad (18 deg from the vertical).
  BenchmarkDesignParameters p{};
  p.w = 1.02;
  p.c = 0.08;
  p.lambda = std::numbers::pi / 10.0;
  p.g = 9.81;
  p.rR = 0.3;
  p.mR = 2.0;
  p.IRxx = 0.0603;
  p.IRyy = 0.12;
  p.xB = 0.3;
  p.zB = -0.9;
  p.mB = 85.0;
  p.IBxx = 9.2;
  p.IByy = 11.0;
  p.IBzz = 2.8;
  p.IBxz = 2.4;
  p.xH = 0.9;
  p.zH = -0.7;
  p.mH = 4.0;
  p.IHxx = 0.05892;
  p.IHyy = 0.06;
  p.IHzz = 0.00708;
  p.IHxz = -0.00756;
  p.rF = 0.35;
  p.mF = 3.0;
  p.IFxx = 0.1405;
  p.IFyy = 0.28;
  return p;
}

BenchmarkDesignParameters BenchmarkDesignParameters::bdp_default() {
  // tests/reference/bdp_parameters.json "benchmark_design_parameters": the benchmark with
  // the rear frame carrying only the lower body (mass 0.45*85 + 6 kg, CoG at L1/2 = 0.55 m,
  // inertias a quarter of MP's) and the front frame carrying the arms (IHxx, IHyy x 12).
  BenchmarkDesignParameters p = meijaard2007();
  p.zB = -0.55;
  p.mB = 44.25;
  p.IBxx = 2.3;
  p.IByy = 2.75;
  p.IBzz = 0.7;
  p.IBxz = 0.6;
  p.IHxx = 0.70704;
  p.IHyy = 0.72;
  return p;
}

BenchmarkMatrices benchmark_matrices(const BenchmarkDesignParameters& p) {
  validate(p);
  const double sin_lambda = std::sin(p.lambda);
  const double cos_lambda = std::cos(p.lambda);

  // Total mass and centre of mass of the whole bicycle, [MP] App. A (mT, xT, zT). The wheel
  // centres are at heights -rR and -rF (z points down).
  const double mT = p.mR + p.mB + p.mH + p.mF;
  const double xT = (p.xB * p.mB + p.xH * p.mH + p.w * p.mF) / mT;
  const double zT = (-p.rR * p.mR + p.zB * p.mB + p.zH * p.mH - p.rF * p.mF) / mT;

  // Mass moments of inertia of the whole bicycle about the rear contact point, [MP] App.
  // A (ITxx, ITxz, ITzz). The wheels are axisymmetric, so IRzz = IRxx and IFzz = IFxx.
  const double IRzz = p.IRxx;
  const double IFzz = p.IFxx;
  const double ITxx = p.IRxx + p.IBxx + p.IHxx + p.IFxx + p.mR * p.rR * p.rR + p.mB * p.zB * p.zB +
                      p.mH * p.zH * p.zH + p.mF * p.rF * p.rF;
  const double ITxz = p.IBxz + p.IHxz - p.mB * p.xB * p.zB - p.mH * p.xH * p.zH + p.mF * p.w * p.rF;
  const double ITzz =
      IRzz + p.IBzz + p.IHzz + IFzz + p.mB * p.xB * p.xB + p.mH * p.xH * p.xH + p.mF * p.w * p.w;

  // The front assembly A (handlebar H plus front wheel F): mass and centre of mass, [MP]
  // App. A (mA, xA, zA), and its inertia about its own centre of mass (IAxx, IAxz, IAzz).
  const double mA = p.mH + p.mF;
  const double xA = (p.xH * p.mH + p.w * p.mF) / mA;
  const double zA = (p.zH * p.mH - p.rF * p.mF) / mA;
  const double IAxx =
      p.IHxx + p.IFxx + p.mH * (p.zH - zA) * (p.zH - zA) + p.mF * (p.rF + zA) * (p.rF + zA);
  const double IAxz = p.IHxz - p.mH * (p.xH - xA) * (p.zH - zA) + p.mF * (p.w - xA) * (p.rF + zA);
  const double IAzz =
      p.IHzz + IFzz + p.mH * (p.xH - xA) * (p.xH - xA) + p.mF * (p.w - xA) * (p.w - xA);

  // Perpendicular distance of the front assembly's centre of mass ahead of the steer axis,
  // [MP] App. A (uA).
  const double uA = (xA - p.w - p.c) * cos_lambda - zA * sin_lambda;

  // Front-assembly inertia about the steer axis and the products with the x and z axes
  // (parallel axis through the steer axis), [MP] App. A (IAll, IAlx, IAlz).
  const double IAll = mA * uA * uA + IAxx * sin_lambda * sin_lambda +
                      2.0 * IAxz * sin_lambda * cos_lambda + IAzz * cos_lambda * cos_lambda;
  const double IAlx = -mA * uA * zA + IAxx * sin_lambda + IAxz * cos_lambda;
  const double IAlz = mA * uA * xA + IAxz * sin_lambda + IAzz * cos_lambda;

  // Ratio of trail to wheelbase projected on the steer axis, [MP] App. A (mu).
  const double mu = p.c / p.w * cos_lambda;

  // Gyrostatic coefficients of the wheels (spin angular momentum per unit speed), [MP]
  // App. A (SR, SF, ST).
  const double SR = p.IRyy / p.rR;
  const double SF = p.IFyy / p.rF;
  const double ST = SR + SF;

  // Static moment term, [MP] App. A (SA).
  const double SA = mA * uA + mu * mT * xT;

  BenchmarkMatrices m;
  // Mass matrix, [MP] App. A (M entries).
  m.M << ITxx, IAlx + mu * ITxz,  //
      IAlx + mu * ITxz, IAll + 2.0 * mu * IAlz + mu * mu * ITzz;

  // Gravity stiffness, [MP] App. A (K0 entries). Symmetric; negative on the diagonal because
  // gravity destabilises an upright bicycle (zT < 0).
  m.K0 << mT * zT, -SA,  //
      -SA, -SA * sin_lambda;

  // Velocity-squared stiffness, [MP] App. A (K2 entries). Only the steer column is nonzero: speed
  // does not stiffen roll directly, it couples steer into the roll and steer equations.
  m.K2 << 0.0, (ST - mT * zT) / p.w * cos_lambda,  //
      0.0, (SA + SF * sin_lambda) / p.w * cos_lambda;

  // Velocity damping-like matrix, [MP] App. A (C1 entries): gyroscopic wheel terms and the
  // inertial terms of the curving rear frame and steering front assembly.
  m.C1 << 0.0, mu * ST + SF * cos_lambda + ITxz / p.w * cos_lambda - mu * mT * zT,  //
      -(mu * ST + SF * cos_lambda), IAlz / p.w * cos_lambda + mu * (SA + ITzz / p.w * cos_lambda);
  return m;
}

std::vector<std::complex<double>> benchmark_eigenvalues(const BenchmarkMatrices& m, double g,
                                                        double v) {
  Eigen::RealSchur<Eigen::Matrix4d> schur(4);
  schur.computeFromHessenberg(upper_hessenberg(state_matrix(m, g, v)), Eigen::Matrix4d::Identity(),
                              /*computeU=*/false);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("benchmark_eigenvalues: the QR iteration did not converge at v = " +
                             format_value(v));
  }
  // The quasi-triangular T has 1x1 blocks (real eigenvalues) and 2x2 blocks (complex pairs).
  const Eigen::Matrix4d& t = schur.matrixT();
  std::vector<std::complex<double>> eigenvalues;
  eigenvalues.reserve(4);
  for (int i = 0; i < 4;) {
    if (i == 3 || t(i + 1, i) == 0.0) {
      eigenvalues.emplace_back(t(i, i), 0.0);
      i += 1;
    } else {
      // Eigenvalues of [[a, b], [c, d]]: (a + d)/2 +- sqrt(((a - d)/2)^2 + b c). After
      // standardisation by RealSchur a 2x2 block left unsplit has a negative discriminant.
      const double a = t(i, i), b = t(i, i + 1), c = t(i + 1, i), d = t(i + 1, i + 1);
      const double mean = 0.5 * (a + d);
      const double half_difference = 0.5 * (a - d);
      const double discriminant = half_difference * half_difference + b * c;
      if (discriminant >= 0.0) {
        const double root = std::sqrt(discriminant);
        // Larger-magnitude root first, the other from the determinant, to avoid cancellation.
        const double first = mean + std::copysign(root, mean);
        const double second = first != 0.0 ? (a * d - b * c) / first : 0.0;
        eigenvalues.emplace_back(first, 0.0);
        eigenvalues.emplace_back(second, 0.0);
      } else {
        const double imaginary = std::sqrt(-discriminant);
        eigenvalues.emplace_back(mean, imaginary);
        eigenvalues.emplace_back(mean, -imaginary);
      }
      i += 2;
    }
  }
  return eigenvalues;
}

SelfStabilitySpeeds self_stability_speeds(const BenchmarkMatrices& m, double g) {
  // Weave: the oscillatory pair's real part goes from positive to non-positive. The scan
  // starts just above zero speed; below the bifurcation speed the pair does not exist, so
  // the first accepted bracket lies above it.
  const std::optional<double> weave =
      find_crossing(m, g, kScanStep, /*to_negative=*/true, &max_oscillatory_real_part);
  if (!weave) {
    throw std::runtime_error(
        "self_stability_speeds: no weave speed (oscillatory eigenvalues crossing into the left "
        "half plane) in (0, 20] m/s");
  }
  // Capsize: a real eigenvalue goes from negative to non-negative. Searched only above the
  // weave speed: at low speed the real (capsize-like) roots are positive and cross downward
  // near the bifurcation, which is not the capsize crossing.
  const std::optional<double> capsize =
      find_crossing(m, g, *weave, /*to_negative=*/false, &max_real_eigenvalue);
  if (!capsize) {
    throw std::runtime_error(
        "self_stability_speeds: no capsize speed (a real eigenvalue crossing into the right half "
        "plane) above the weave speed " +
        format_value(*weave) + " m/s in (0, 20] m/s");
  }
  return {*weave, *capsize};
}

}  // namespace bikeofc::core
