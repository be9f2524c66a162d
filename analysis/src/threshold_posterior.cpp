// The grid posterior of a psychometric curve (threshold_posterior.hpp).

#include "bikeofc/analysis/threshold_posterior.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace bikeofc::analysis {
namespace {

// Outcome probabilities are kept off 0 and 1 so that one outcome the model calls impossible
// (a lapse-free curve far from its threshold) cannot zero the whole posterior.
constexpr double kProbabilityFloor = 1e-9;

std::vector<double> log_spaced(double low, double high, int count) {
  std::vector<double> values(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double fraction = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    values[static_cast<std::size_t>(i)] = low * std::exp(fraction * std::log(high / low));
  }
  return values;
}

}  // namespace

std::optional<std::string> ThresholdPrior::error() const {
  const auto count_error = [](std::string_view name, int value, int low,
                              int high) -> std::optional<std::string> {
    if (value >= low && value <= high) return std::nullopt;
    std::string message(name);
    message.append(" = ").append(std::to_string(value)).append(": must be in [");
    message.append(std::to_string(low)).append(", ").append(std::to_string(high)).append("]");
    return message;
  };
  if (auto problem = count_error("threshold_points", threshold_points, kMinThresholdPoints,
                                 kMaxThresholdPoints))
    return problem;
  if (auto problem = count_error("slope_points", slope_points, kMinSlopePoints, kMaxSlopePoints))
    return problem;
  if (auto problem = count_error("lapse_points", lapse_points, kMinLapsePoints, kMaxLapsePoints))
    return problem;
  if (!(slope_min > 0.0) || !(slope_max >= slope_min) || !std::isfinite(slope_max)) {
    return "slope_min, slope_max = " + std::to_string(slope_min) + ", " +
           std::to_string(slope_max) + ": must satisfy 0 < slope_min <= slope_max";
  }
  if (!(lapse_max >= 0.0 && lapse_max <= kMaxLapse)) {
    return "lapse_max = " + std::to_string(lapse_max) + ": must be in [0, " +
           std::to_string(kMaxLapse) + "]";
  }
  if (lapse_points > 1 && lapse_max == 0.0) return "lapse_points > 1 needs lapse_max > 0";
  return std::nullopt;
}

PsychometricGrid::PsychometricGrid(PsychometricShape shape, ThresholdPrior prior,
                                   std::vector<double> levels)
    : shape_(shape), prior_(prior), levels_(std::move(levels)) {
  if (const auto problem = prior_.error()) throw std::invalid_argument(*problem);
  if (!(shape_.target > 0.0 && shape_.target < 1.0)) {
    throw std::invalid_argument("target must be in (0, 1)");
  }
  if (levels_.empty()) throw std::invalid_argument("no candidate levels");
  thresholds_.resize(static_cast<std::size_t>(prior_.threshold_points));
  for (std::size_t i = 0; i < thresholds_.size(); ++i) {
    thresholds_[i] = (static_cast<double>(i) + 0.5) / static_cast<double>(thresholds_.size());
  }
  slopes_ = log_spaced(prior_.slope_min, prior_.slope_max, prior_.slope_points);
  lapses_.resize(static_cast<std::size_t>(prior_.lapse_points));
  for (std::size_t i = 0; i < lapses_.size(); ++i) {
    lapses_[i] = lapses_.size() == 1 ? 0.0
                                     : prior_.lapse_max * static_cast<double>(i) /
                                           static_cast<double>(lapses_.size() - 1);
  }
  const std::size_t points = size();
  skid_.resize(levels_.size() * points);
  log_skid_.resize(skid_.size());
  log_survive_.resize(skid_.size());
  for (std::size_t level = 0; level < levels_.size(); ++level) {
    for (std::size_t point = 0; point < points; ++point) {
      const PsychometricCurve curve{shape_, threshold(point), slope(point), lapse(point),
                                    lapse(point)};
      const double p = std::clamp(curve.skid_probability(levels_[level]), kProbabilityFloor,
                                  1.0 - kProbabilityFloor);
      const std::size_t index = level * points + point;
      skid_[index] = p;
      log_skid_[index] = std::log(p);
      log_survive_[index] = std::log1p(-p);
    }
  }
}

double PsychometricGrid::threshold(std::size_t point) const {
  return thresholds_[point / points_per_threshold()];
}
double PsychometricGrid::slope(std::size_t point) const {
  return slopes_[(point / lapses_.size()) % slopes_.size()];
}
double PsychometricGrid::lapse(std::size_t point) const { return lapses_[point % lapses_.size()]; }

const double* PsychometricGrid::skid_probabilities(std::size_t level) const {
  return skid_.data() + level * size();
}
const double* PsychometricGrid::log_skid(std::size_t level) const {
  return log_skid_.data() + level * size();
}
const double* PsychometricGrid::log_survive(std::size_t level) const {
  return log_survive_.data() + level * size();
}

ThresholdPosterior::ThresholdPosterior(std::shared_ptr<const PsychometricGrid> grid)
    : grid_(std::move(grid)), log_posterior_(grid_->size(), 0.0) {}

void ThresholdPosterior::observe(std::size_t level, std::int64_t skids, std::int64_t trials) {
  if (skids < 0 || trials < skids || level >= grid_->levels().size()) {
    throw std::invalid_argument("observe: counts or level out of range");
  }
  if (trials == 0) return;
  const double* log_skid = grid_->log_skid(level);
  const double* log_survive = grid_->log_survive(level);
  const double k = static_cast<double>(skids);
  const double rest = static_cast<double>(trials - skids);
  for (std::size_t i = 0; i < log_posterior_.size(); ++i) {
    log_posterior_[i] += k * log_skid[i] + rest * log_survive[i];
  }
  weights_current_ = false;
}

void ThresholdPosterior::observe_expected(std::size_t level, double p) {
  const double* log_skid = grid_->log_skid(level);
  const double* log_survive = grid_->log_survive(level);
  for (std::size_t i = 0; i < log_posterior_.size(); ++i) {
    log_posterior_[i] += p * log_skid[i] + (1.0 - p) * log_survive[i];
  }
  weights_current_ = false;
}

const std::vector<double>& ThresholdPosterior::weights() const {
  if (!weights_current_) {
    const double peak = *std::max_element(log_posterior_.begin(), log_posterior_.end());
    weights_.resize(log_posterior_.size());
    double total = 0.0;
    for (std::size_t i = 0; i < weights_.size(); ++i) {
      weights_[i] = std::exp(log_posterior_[i] - peak);
      total += weights_[i];
    }
    for (double& weight : weights_) weight /= total;
    weights_current_ = true;
  }
  return weights_;
}

std::vector<double> ThresholdPosterior::threshold_marginal() const {
  const std::vector<double>& w = weights();
  const std::size_t block = grid_->points_per_threshold();
  std::vector<double> marginal(w.size() / block, 0.0);
  for (std::size_t i = 0; i < w.size(); ++i) marginal[i / block] += w[i];
  return marginal;
}

double ThresholdPosterior::predicted_skid_probability(std::size_t level) const {
  const std::vector<double>& w = weights();
  const double* p = grid_->skid_probabilities(level);
  double total = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) total += w[i] * p[i];
  return total;
}

ThresholdEstimate ThresholdPosterior::estimate(double credibility) const {
  if (!(credibility > 0.0 && credibility < 1.0)) {
    throw std::invalid_argument("credibility must be in (0, 1)");
  }
  const std::vector<double> marginal = threshold_marginal();
  const double cell = 1.0 / static_cast<double>(marginal.size());
  // The quantile of the piecewise-uniform distribution: each cell's mass spread over it.
  const auto quantile = [&](double q) {
    double below = 0.0;
    for (std::size_t i = 0; i < marginal.size(); ++i) {
      if (below + marginal[i] >= q && marginal[i] > 0.0) {
        return (static_cast<double>(i) + (q - below) / marginal[i]) * cell;
      }
      below += marginal[i];
    }
    return 1.0;
  };
  ThresholdEstimate result;
  result.threshold = quantile(0.5);
  result.lower = quantile((1.0 - credibility) / 2.0);
  result.upper = quantile((1.0 + credibility) / 2.0);
  const std::vector<double>& w = weights();
  double log_slope = 0.0;
  double lapse = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    log_slope += w[i] * std::log(grid_->slope(i));
    lapse += w[i] * grid_->lapse(i);
  }
  result.curve =
      PsychometricCurve{grid_->shape(), result.threshold, std::exp(log_slope), lapse, lapse};
  return result;
}

}  // namespace bikeofc::analysis
