#include "threshold/coordinator/threshold_rounds.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "bikeofc/analysis/psi_placement.hpp"
#include "bikeofc/protocol/messages.hpp"
#include "bikeofc/spec/threshold_edges.hpp"

namespace bikeofc::coordinator {

struct ThresholdRounds::Threshold {
  std::int64_t grid_point = 0;
  std::string edge;                  // spec::ThresholdEdgeName
  nlohmann::json values;             // the grid point's values
  analysis::StimulusAxis axis;       // the edge's part of the stimulus range
  std::vector<std::int64_t> levels;  // the spec's level index of each candidate level
  std::int64_t first_trial = 0;      // trial numbers of this threshold start here
  analysis::ThresholdPosterior posterior;
  analysis::ThresholdEstimate estimate{};
  std::int64_t trials = 0;  // in the rounds stored
  std::int64_t skids = 0;
  std::int64_t rounds = 0;
  std::string status{spec::ThresholdStatus::kRunning};
  std::vector<std::size_t> round{};  // the current round's candidate levels, ascending
};

namespace {

// The index of (point, trial) in `stored` (sorted by point and trial), or -1.
std::ptrdiff_t find_stored(const std::vector<storage::TrialOutcomeKey>& stored, std::int64_t point,
                           std::int64_t trial) {
  const auto it = std::lower_bound(stored.begin(), stored.end(), std::make_pair(point, trial),
                                   [](const storage::TrialOutcomeKey& key, const auto& wanted) {
                                     return std::make_pair(key.point, key.trial) < wanted;
                                   });
  if (it == stored.end() || it->point != point || it->trial != trial) return -1;
  return it - stored.begin();
}

}  // namespace

ThresholdRounds::ThresholdRounds(std::int64_t experiment_id, const spec::ExperimentSpec& experiment)
    : experiment_id_(experiment_id) {
  const auto* computation = std::get_if<spec::ThresholdComputation>(&experiment.computation);
  if (computation == nullptr) throw std::invalid_argument("not a threshold experiment");
  computation_ = *computation;
  levels_ = computation_.levels;
  const std::int64_t grid_points = experiment.point_count() / levels_;

  // One model grid per edge, shared by every grid point's threshold of that edge.
  struct Edge {
    spec::ThresholdEdge edge;
    std::vector<std::int64_t> levels;  // the levels on its part of the range
    std::shared_ptr<const analysis::PsychometricGrid> grid;
  };
  std::vector<Edge> edges;
  for (spec::ThresholdEdge& edge : spec::threshold_edges(computation_)) {
    std::vector<std::int64_t> levels;
    std::vector<double> units;
    for (std::int64_t level = 0; level < levels_; ++level) {
      const double value = spec::threshold_level(computation_, level);
      if (value < edge.axis.low || value > edge.axis.high) continue;
      levels.push_back(level);
      units.push_back(std::clamp(edge.axis.to_unit(value), 0.0, 1.0));
    }
    auto grid = std::make_shared<const analysis::PsychometricGrid>(edge.shape, computation_.prior,
                                                                   std::move(units));
    edges.push_back({std::move(edge), std::move(levels), std::move(grid)});
  }

  for (std::int64_t grid_point = 0; grid_point < grid_points; ++grid_point) {
    nlohmann::json values = experiment.point(grid_point * levels_).values;
    values.erase(computation_.stimulus);
    for (const Edge& edge : edges) {
      Threshold threshold{.grid_point = grid_point,
                          .edge = edge.edge.name,
                          .values = values,
                          .axis = edge.edge.axis,
                          .levels = edge.levels,
                          .first_trial = edge.edge.first_trial,
                          .posterior = analysis::ThresholdPosterior(edge.grid)};
      threshold.estimate = threshold.posterior.estimate(computation_.credibility);
      threshold.round = analysis::place_round(
          threshold.posterior,
          static_cast<int>(std::min(computation_.round_size, computation_.trial_budget)));
      std::sort(threshold.round.begin(), threshold.round.end());
      thresholds_.push_back(std::move(threshold));
    }
  }
}

ThresholdRounds::~ThresholdRounds() = default;

std::vector<Job> ThresholdRounds::advance(const std::vector<storage::TrialOutcomeKey>& stored) {
  std::vector<Job> jobs;
  // Trials of incomplete rounds found in `stored` wait in unconsumed_ for the rest of their
  // round, so that a caller may pass only the trials stored since its last call.
  std::vector<char> keep(stored.size(), 0);
  for (Threshold& threshold : thresholds_) {
    while (threshold.status == spec::ThresholdStatus::kRunning) {
      // The round's trials and whether each is stored.
      std::map<std::size_t, std::pair<std::int64_t, std::int64_t>> counts;  // level: skids, n
      std::vector<std::int64_t> missing;                                // trial numbers, ascending
      std::vector<std::ptrdiff_t> found_here;                           // in `stored`
      std::vector<std::pair<std::int64_t, std::int64_t>> found_before;  // in unconsumed_
      for (std::size_t i = 0; i < threshold.round.size(); ++i) {
        const std::size_t candidate = threshold.round[i];
        const std::int64_t point = threshold.grid_point * levels_ + threshold.levels[candidate];
        const std::int64_t trial =
            threshold.first_trial + threshold.trials + static_cast<std::int64_t>(i);
        bool skid = false;
        if (const std::ptrdiff_t at = find_stored(stored, point, trial); at >= 0) {
          skid = stored[static_cast<std::size_t>(at)].skid;
          found_here.push_back(at);
        } else if (auto before = unconsumed_.find({point, trial}); before != unconsumed_.end()) {
          skid = before->second;
          found_before.push_back(before->first);
        } else {
          missing.push_back(static_cast<std::int64_t>(i));
          continue;
        }
        auto& [skids, trials] = counts[candidate];
        skids += skid ? 1 : 0;
        ++trials;
      }
      if (!missing.empty()) {
        for (const std::ptrdiff_t at : found_here) keep[static_cast<std::size_t>(at)] = 1;
      } else {
        for (const auto& key : found_before) unconsumed_.erase(key);
        for (const std::ptrdiff_t at : found_here) {
          const storage::TrialOutcomeKey& key = stored[static_cast<std::size_t>(at)];
          unconsumed_.erase({key.point, key.trial});  // passed before too
        }
      }
      if (!missing.empty()) {
        // Runs of consecutive trials at one level are one job.
        for (std::size_t begin = 0; begin < missing.size();) {
          const std::size_t candidate = threshold.round[static_cast<std::size_t>(missing[begin])];
          std::size_t end = begin + 1;
          while (end < missing.size() && missing[end] == missing[end - 1] + 1 &&
                 threshold.round[static_cast<std::size_t>(missing[end])] == candidate &&
                 end - begin < static_cast<std::size_t>(protocol::max_job_trials)) {
            ++end;
          }
          const std::int64_t point = threshold.grid_point * levels_ + threshold.levels[candidate];
          jobs.push_back(
              {experiment_id_, point,
               protocol::TrialRange{threshold.first_trial + threshold.trials + missing[begin],
                                    static_cast<std::int32_t>(end - begin)}});
          begin = end;
        }
        break;
      }
      for (const auto& [candidate, count] : counts) {
        threshold.posterior.observe(candidate, count.first, count.second);
        threshold.skids += count.first;
      }
      threshold.trials += static_cast<std::int64_t>(threshold.round.size());
      ++threshold.rounds;
      threshold.round.clear();
      threshold.estimate = threshold.posterior.estimate(computation_.credibility);
      const double width = threshold.axis.from_unit(threshold.estimate.upper) -
                           threshold.axis.from_unit(threshold.estimate.lower);
      if (computation_.interval_width && width <= *computation_.interval_width) {
        threshold.status = spec::ThresholdStatus::kConverged;
      } else if (threshold.trials >= computation_.trial_budget) {
        threshold.status = spec::ThresholdStatus::kBudgetSpent;
      } else {
        threshold.round = analysis::place_round(
            threshold.posterior,
            static_cast<int>(
                std::min(computation_.round_size, computation_.trial_budget - threshold.trials)));
        std::sort(threshold.round.begin(), threshold.round.end());
      }
    }
  }
  for (std::size_t i = 0; i < stored.size(); ++i) {
    if (keep[i]) unconsumed_[{stored[i].point, stored[i].trial}] = stored[i].skid;
  }
  return jobs;
}

bool ThresholdRounds::done() const {
  return std::all_of(thresholds_.begin(), thresholds_.end(), [](const Threshold& threshold) {
    return threshold.status != spec::ThresholdStatus::kRunning;
  });
}

std::vector<storage::StoredThreshold> ThresholdRounds::rows() const {
  std::vector<storage::StoredThreshold> rows;
  rows.reserve(thresholds_.size());
  for (const Threshold& threshold : thresholds_) {
    const analysis::ThresholdEstimate& estimate = threshold.estimate;
    storage::StoredThreshold row;
    row.experiment_id = experiment_id_;
    row.grid_point = threshold.grid_point;
    row.edge = threshold.edge;
    row.values = threshold.values;
    row.status = threshold.status;
    row.estimate = threshold.axis.from_unit(estimate.threshold);
    row.interval_low = threshold.axis.from_unit(estimate.lower);
    row.interval_high = threshold.axis.from_unit(estimate.upper);
    row.credibility = computation_.credibility;
    row.trials = threshold.trials;
    row.skids = threshold.skids;
    row.rounds = threshold.rounds;
    row.curve_threshold = threshold.axis.from_unit(estimate.curve.threshold);
    row.curve_slope = estimate.curve.slope;
    row.curve_lapse = estimate.curve.lapse_low;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace bikeofc::coordinator
