#include "bikeofc/coordinator/result_checks.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>

namespace bikeofc::coordinator {
namespace {

bool non_negative(double value) { return std::isfinite(value) && value >= 0.0; }

std::string field(const char* name, double value, const char* rule) {
  return std::string(name) + " = " + std::to_string(value) + ": " + rule;
}

}  // namespace

std::optional<std::string> implausible_trial(const protocol::TrialOutcome& outcome,
                                             const core::PointSpec& point) {
  const core::TrialResult& r = outcome.result;
  const double h = point.trial.control_interval();
  const auto intervals = static_cast<std::int64_t>(std::llround(point.trial.duration / h));
  if (!non_negative(r.rms_cog_lean))
    return field("rms_cog_lean", r.rms_cog_lean, "must be finite and >= 0");
  if (!non_negative(r.rms_steer)) return field("rms_steer", r.rms_steer, "must be finite and >= 0");
  if (!non_negative(r.rms_upper_lean))
    return field("rms_upper_lean", r.rms_upper_lean, "must be finite and >= 0");
  if (!non_negative(r.max_curvature))
    return field("max_curvature", r.max_curvature, "must be finite and >= 0");
  if (!non_negative(r.max_steer_rate))
    return field("max_steer_rate", r.max_steer_rate, "must be finite and >= 0");
  if (!non_negative(outcome.run_seconds) || outcome.run_seconds > 86400.0) {
    return field("run_seconds", outcome.run_seconds, "must be in [0, 86400]");
  }
  if (r.intervals < 1 || r.intervals > intervals) {
    return "intervals = " + std::to_string(r.intervals) + ": must be in [1, " +
           std::to_string(intervals) + "]";
  }
  // [W]'s balance metric is the bikebot's (its (11)): there, a mean of |F|; elsewhere none.
  const bool bikebot = point.model.kind == core::ModelKind::bikebot;
  if (r.balance_metric.has_value() != bikebot) {
    return std::string(bikebot ? "balance_metric absent: a bikebot trial has one"
                               : "balance_metric present: only a bikebot trial has one");
  }
  if (r.balance_metric && !non_negative(*r.balance_metric))
    return field("balance_metric", *r.balance_metric, "must be finite and >= 0");
  if (r.fell && !r.skid) return std::string("fell without skid: a fall counts as a skid");
  if (!r.skid) {
    if (r.skid_time) return field("skid_time", *r.skid_time, "must be absent without a skid");
    if (r.intervals != intervals) {
      return "intervals = " + std::to_string(r.intervals) + ": a trial without skid runs all " +
             std::to_string(intervals);
    }
    if (r.max_curvature > point.trial.max_curvature) {
      return field("max_curvature", r.max_curvature,
                   "above the skid threshold in a trial without skid");
    }
  } else if (!r.skid_time) {
    return std::string("skid_time absent: a skid has a time");
  } else if (!std::isfinite(*r.skid_time) ||
             std::abs(*r.skid_time - static_cast<double>(r.intervals) * h) > 0.5 * h) {
    return field("skid_time", *r.skid_time, "must be the end of the last interval (intervals x h)");
  }
  if (!r.fell) {
    if (r.rms_steer > point.trial.max_steer_angle) {
      return field("rms_steer", r.rms_steer, "above max_steer_angle in a trial that did not fall");
    }
    constexpr double full_turn = 2.0 * std::numbers::pi;
    if (r.rms_cog_lean >= full_turn)
      return field("rms_cog_lean", r.rms_cog_lean, "must be < 2 pi without a fall");
    if (r.rms_upper_lean >= full_turn) {
      return field("rms_upper_lean", r.rms_upper_lean, "must be < 2 pi without a fall");
    }
  }
  return std::nullopt;
}

namespace {

// A measure's moments as core::MeasureMoments::add leaves them over `expected` values, each
// in [low, high].
std::optional<std::string> implausible_moments(const char* name, const core::MeasureMoments& m,
                                               std::int64_t expected, double low, double high) {
  const std::string what = std::string(name) + " ";
  if (m.count != expected) {
    return what + "count = " + std::to_string(m.count) + ": must be " + std::to_string(expected);
  }
  if (m.count == 0) {
    if (m.mean != 0.0 || m.m2 != 0.0 || m.min != 0.0 || m.max != 0.0)
      return what + "moments of no trials must be 0";
    return std::nullopt;
  }
  if (!std::isfinite(m.mean) || !std::isfinite(m.m2) || !std::isfinite(m.min) ||
      !std::isfinite(m.max)) {
    return what + "moments must be finite";
  }
  if (!(m.min >= low && m.max <= high)) {
    return what + "range [" + std::to_string(m.min) + ", " + std::to_string(m.max) +
           "]: must lie in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
  }
  // Welford's mean is a rounded convex combination: a few ulps beyond an extreme at most.
  const double slack = 1e-12 * std::max(std::abs(m.min), std::abs(m.max));
  if (!(m.min <= m.max && m.mean >= m.min - slack && m.mean <= m.max + slack))
    return what + "mean = " + std::to_string(m.mean) + ": must lie in [min, max]";
  const double spread = m.max - m.min;
  if (!(m.m2 >= 0.0 &&
        m.m2 <= static_cast<double>(m.count) * spread * spread * (1.0 + 1e-9) + 1e-300)) {
    return what + "m2 = " + std::to_string(m.m2) + ": must be in [0, count (max - min)^2]";
  }
  if (m.count == 1 && (m.m2 != 0.0 || m.mean != m.min || m.min != m.max))
    return what + "moments of one trial: m2 = 0 and mean = min = max";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> implausible_block(const core::TrialBlockSummary& block,
                                             const core::PointSpec& point) {
  const double h = point.trial.control_interval();
  const double intervals = std::round(point.trial.duration / h);
  const std::int64_t steady = block.trials - block.skids;
  const bool bikebot = point.model.kind == core::ModelKind::bikebot;
  constexpr double full_turn = 2.0 * std::numbers::pi;
  constexpr double any = std::numeric_limits<double>::max();
  const struct {
    const char* name;
    const core::MeasureMoments& moments;
    std::int64_t count;
    double low, high;
  } measures[] = {
      {"skid_time", block.skid_time, block.skids, 0.5 * h, (intervals + 0.5) * h},
      {"rms_cog_lean", block.rms_cog_lean, steady, 0.0, std::nextafter(full_turn, 0.0)},
      {"max_curvature", block.max_curvature, steady, 0.0, point.trial.max_curvature},
      {"max_steer_rate", block.max_steer_rate, steady, 0.0, any},
      {"rms_steer", block.rms_steer, steady, 0.0, point.trial.max_steer_angle},
      {"rms_upper_lean", block.rms_upper_lean, steady, 0.0, std::nextafter(full_turn, 0.0)},
      {"balance_metric", block.balance_metric, bikebot ? block.trials : 0, 0.0, any},
  };
  static_assert(std::size(measures) == 7, "every measure of BIKEOFC_SUMMARY_MEASURES");
  for (const auto& measure : measures) {
    if (auto why = implausible_moments(measure.name, measure.moments, measure.count, measure.low,
                                       measure.high)) {
      return why;
    }
  }
  if (!non_negative(block.run_seconds) || block.run_seconds > 86400.0 * block.trials)
    return field("run_seconds", block.run_seconds, "must be in [0, 86400] a trial");
  return std::nullopt;
}

std::optional<std::string> implausible_stability(const protocol::StabilityOutcome& outcome,
                                                 const core::PointSpec& point) {
  const core::PointStability& s = outcome.stability;
  if (!non_negative(s.sampled.spectral_radius)) {
    return field("spectral_radius", s.sampled.spectral_radius, "must be finite and >= 0");
  }
  if (s.sampled.dimension < 1)
    return "dimension = " + std::to_string(s.sampled.dimension) + ": must be >= 1";
  const double h = point.trial.control_interval();
  if (!(std::abs(s.sampled.control_interval - h) <= 1e-12 * h)) {
    return field("control_interval", s.sampled.control_interval,
                 "must be the point's control interval 2 dt");
  }
  if (const auto& c = s.continuous) {
    if (!std::isfinite(c->spectral_abscissa))
      return field("spectral_abscissa", c->spectral_abscissa, "must be finite");
    if (!non_negative(c->rightmost_frequency)) {
      return field("rightmost_frequency", c->rightmost_frequency, "must be finite and >= 0");
    }
    if (!(c->residual >= 0.0) && !std::isnan(c->residual))
      return field("residual", c->residual, "must be >= 0");
  }
  if (!non_negative(outcome.run_seconds) || outcome.run_seconds > 86400.0) {
    return field("run_seconds", outcome.run_seconds, "must be in [0, 86400]");
  }
  return std::nullopt;
}

}  // namespace bikeofc::coordinator
