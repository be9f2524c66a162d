// The Psi method's placement of a round of trials (psi_placement.hpp).

#include "bikeofc/analysis/psi_placement.hpp"

#include <cmath>
#include <stdexcept>

namespace bikeofc::analysis {
namespace {

double x_log_x(double x) { return x > 0.0 ? x * std::log(x) : 0.0; }

}  // namespace

std::vector<double> expected_threshold_entropy(const ThresholdPosterior& posterior) {
  const PsychometricGrid& grid = posterior.grid();
  const std::vector<double>& w = posterior.weights();
  const std::size_t block = grid.points_per_threshold();
  const std::size_t cells = grid.size() / block;
  std::vector<double> entropy(grid.levels().size());
  for (std::size_t level = 0; level < entropy.size(); ++level) {
    const double* p = grid.skid_probabilities(level);
    // With a_t = P(threshold in t, skid) and b_t = P(threshold in t, survive), the expected
    // entropy sum_o P(o) H(threshold | o) is P1 ln P1 + P0 ln P0 - sum_t (a_t ln a_t + b_t ln b_t).
    double skid_total = 0.0;
    double survive_total = 0.0;
    double joint = 0.0;
    for (std::size_t t = 0; t < cells; ++t) {
      double a = 0.0;
      double b = 0.0;
      for (std::size_t i = t * block; i < (t + 1) * block; ++i) {
        a += w[i] * p[i];
        b += w[i] * (1.0 - p[i]);
      }
      skid_total += a;
      survive_total += b;
      joint += x_log_x(a) + x_log_x(b);
    }
    entropy[level] = x_log_x(skid_total) + x_log_x(survive_total) - joint;
  }
  return entropy;
}

std::vector<std::size_t> place_round(const ThresholdPosterior& posterior, int trials) {
  if (trials < 1) throw std::invalid_argument("a round needs at least one trial");
  ThresholdPosterior fantasy = posterior;
  std::vector<std::size_t> chosen;
  chosen.reserve(static_cast<std::size_t>(trials));
  for (int k = 0; k < trials; ++k) {
    const std::vector<double> entropy = expected_threshold_entropy(fantasy);
    std::size_t best = 0;
    for (std::size_t level = 1; level < entropy.size(); ++level) {
      if (entropy[level] < entropy[best]) best = level;
    }
    chosen.push_back(best);
    if (k + 1 < trials) fantasy.observe_expected(best, fantasy.predicted_skid_probability(best));
  }
  return chosen;
}

}  // namespace bikeofc::analysis
