#include "bikeofc/core/plant_eigenvalues.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "bikeofc/core/meijaard_benchmark.hpp"
#include "linearisation.hpp"

namespace bikeofc::core {
namespace {

constexpr double kBisectionWidth = 1e-10;  // [m/s]
// An eigenvalue counts as complex when its imaginary part exceeds this [1/s]: a real
// eigenvalue of a nonsymmetric 6x6 solve carries an imaginary part of rounding size only.
constexpr double kComplexThreshold = 1e-9;

Spectrum sorted(Spectrum values) {
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return values;
}

bool stable(const Spectrum& spectrum) { return spectrum.front().real() < 0.0; }

}  // namespace

Spectrum plant_spectrum(const ModelSpec& model, double speed) {
  const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> solver(linearise(model, speed).A, false);
  return sorted(Spectrum(solver.eigenvalues().begin(), solver.eigenvalues().end()));
}

Spectrum bicycle_spectrum(const ModelSpec& model, double speed) {
  return sorted(benchmark_eigenvalues(benchmark_matrices(model.bdp.bicycle), model.gravity, speed));
}

std::vector<StabilityChange> stability_changes(const std::function<Spectrum(double)>& spectrum,
                                               const std::vector<double>& speeds) {
  std::vector<StabilityChange> changes;
  for (std::size_t i = 1; i < speeds.size(); ++i) {
    double low = speeds[i - 1], high = speeds[i];
    const bool stable_low = stable(spectrum(low));
    if (stable_low == stable(spectrum(high))) continue;
    while (high - low > kBisectionWidth) {
      const double middle = 0.5 * (low + high);
      (stable(spectrum(middle)) == stable_low ? low : high) = middle;
    }
    const double speed = 0.5 * (low + high);
    const bool oscillatory = std::abs(spectrum(speed).front().imag()) > kComplexThreshold;
    changes.push_back({speed, !stable_low, oscillatory});
  }
  return changes;
}

}  // namespace bikeofc::core
