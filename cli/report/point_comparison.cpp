// Comparing two sweep points from their stored trials (point_comparison.hpp).

#include "point_comparison.hpp"

#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <variant>

#include "bikeofc/analysis/distributions.hpp"
#include "bikeofc/kinds/report_kinds.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {

namespace {

void add_trial(ComparedPoint& side, const storage::StoredTrial& trial) {
  side.skids.emplace(trial.trial, trial.result.skid);
  side.trials.emplace(trial.trial, trial.result);
}

void add_blocks(ComparedPoint& side, const std::vector<storage::StoredTrialBlock>& rows) {
  for (const storage::StoredTrialBlock& row : rows) {
    for (std::int32_t k = 0; k < row.block.trials; ++k)
      side.skids.emplace(row.block.first_trial + k, ((row.block.skid_bits >> k) & 1U) != 0);
  }
}

}  // namespace

ComparedPoint read_compared_point(storage::ResultStore& store, const std::string& text,
                                  const std::string& db) {
  const std::size_t colon = text.find(':');
  std::int64_t experiment_id = 0, point = 0;
  try {
    std::size_t used = 0;
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    experiment_id = std::stoll(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("trailing text");
    point = std::stoll(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1) throw std::invalid_argument("trailing text");
  } catch (const std::logic_error&) {
    throw UsageError(text + ": a point is EXPERIMENT:POINT, e.g. 3:12");
  }
  ComparedPoint side;
  side.label = text;
  const auto experiment = store.experiment(experiment_id);
  if (!experiment)
    throw UsageError(text + ": no experiment " + std::to_string(experiment_id) + " in '" + db +
                     "'");
  side.experiment = *experiment;
  const spec::ExperimentSpec spec =
      spec::parse_experiment(nlohmann::json::parse(experiment->spec_json));
  const bool compares = std::visit(
      []<class Kind>(const Kind&) { return ReportKind<Kind>::kComparesTrials; }, spec.computation);
  if (!compares)
    throw UsageError(text + ": experiment " + std::to_string(experiment_id) + " is a " +
                     spec::kind_name(spec.computation) + " experiment; compare compares trials");
  if (point < 0 || point >= spec.point_count())
    throw UsageError(text + ": experiment " + std::to_string(experiment_id) + " has points 0 to " +
                     std::to_string(spec.point_count() - 1));
  side.point = spec.point(point);
  if (spec::stores_summaries(spec.computation)) {
    add_blocks(side, store.trial_blocks(experiment_id, point));
    side.summary = store.point_summaries(experiment_id).at(static_cast<std::size_t>(point));
  } else {
    for (const storage::StoredTrial& trial : store.trials(experiment_id, point))
      add_trial(side, trial);
  }
  if (side.stored() < 2)
    throw UsageError(text + ": has " + std::to_string(side.stored()) +
                     " stored trials; a comparison needs at least 2");
  return side;
}

std::vector<ComparedPoint> read_compared_points(storage::ResultStore& store,
                                                const storage::ExperimentRow& experiment) {
  const spec::ExperimentSpec spec =
      spec::parse_experiment(nlohmann::json::parse(experiment.spec_json));
  std::vector<ComparedPoint> points(static_cast<std::size_t>(spec.point_count()));
  for (std::int64_t i = 0; i < spec.point_count(); ++i) {
    ComparedPoint& point = points[static_cast<std::size_t>(i)];
    point.label = std::to_string(experiment.id) + ":" + std::to_string(i);
    point.experiment = experiment;
    point.point = spec.point(i);
  }
  if (spec::stores_summaries(spec.computation)) {
    const std::vector<storage::PointSummary> summaries = store.point_summaries(experiment.id);
    for (std::size_t i = 0; i < points.size() && i < summaries.size(); ++i)
      points[i].summary = summaries[i];
    for (const storage::StoredTrialBlock& row : store.trial_blocks(experiment.id)) {
      if (row.point >= 0 && row.point < spec.point_count())
        add_blocks(points[static_cast<std::size_t>(row.point)], {row});
    }
  } else {
    for (const storage::StoredTrial& trial : store.trials(experiment.id, std::nullopt)) {
      if (trial.point >= 0 && trial.point < spec.point_count())
        add_trial(points[static_cast<std::size_t>(trial.point)], trial);
    }
  }
  return points;
}

namespace {

// Why two points are not paired, or nullopt when they are.
std::optional<std::string> unpaired_reason(const ComparedPoint& a, const ComparedPoint& b) {
  const core::TrialSettings& ta = a.point.point.trial;
  const core::TrialSettings& tb = b.point.point.trial;
  if (ta.random_numbers != core::RandomNumbers::common ||
      tb.random_numbers != core::RandomNumbers::common)
    return std::string("not both \"random_numbers\": \"common\"");
  if (a.experiment.seed != b.experiment.seed) return std::string("their seeds differ");
  if (ta.dt != tb.dt || ta.duration != tb.duration)
    return std::string("their dt or duration differ");
  return std::nullopt;
}

double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? std::nan("") : sum / static_cast<double>(values.size());
}

}  // namespace

PointComparison compare_points(const ComparedPoint& a, const ComparedPoint& b, double confidence) {
  PointComparison out;
  const double z = analysis::normal_quantile(0.5 + confidence / 2.0);
  const auto why = unpaired_reason(a, b);
  out.paired = !why.has_value();
  out.unpaired_because = why.value_or("");
  // Per-trial measures exist only where both points have trial rows.
  const bool rows = !a.summary && !b.summary;
  out.measures_paired = out.paired && rows;
  // The measures over the trials without skid (as the point summaries give them).
  struct Measure {
    const char* name;
    double core::TrialResult::*member;
    double storage::PointSummary::*mean;
    double storage::PointSummary::*sd;
  };
  const Measure fields[] = {
      {"rms_cog_lean", &core::TrialResult::rms_cog_lean, &storage::PointSummary::rms_cog_lean_mean,
       &storage::PointSummary::rms_cog_lean_sd},
      {"max_curvature", &core::TrialResult::max_curvature,
       &storage::PointSummary::max_curvature_mean, &storage::PointSummary::max_curvature_sd}};
  constexpr std::size_t measure_count = std::size(fields);
  std::vector<std::vector<double>> values_a(measure_count), values_b(measure_count);
  if (out.paired) {
    for (const auto& [trial, skid_a] : a.skids) {
      const auto it = b.skids.find(trial);
      if (it == b.skids.end()) continue;
      const bool skid_b = it->second;
      (skid_a ? (skid_b ? out.counts.both : out.counts.first_only)
              : (skid_b ? out.counts.second_only : out.counts.neither))++;
      if (skid_a || skid_b || !out.measures_paired) continue;
      const core::TrialResult& result_a = a.trials.at(trial);
      const core::TrialResult& result_b = b.trials.at(trial);
      for (std::size_t f = 0; f < measure_count; ++f) {
        values_a[f].push_back(result_a.*fields[f].member);
        values_b[f].push_back(result_b.*fields[f].member);
      }
    }
    out.trials_a = out.trials_b = out.counts.pairs();
    out.skids_a = out.counts.both + out.counts.first_only;
    out.skids_b = out.counts.both + out.counts.second_only;
    if (out.counts.pairs() == 0) throw UsageError("the two points have no trial index in common");
    out.skid_interval = analysis::newcombe_paired_difference(out.counts, z);
    out.mcnemar_p = analysis::mcnemar_exact_p(out.counts.first_only, out.counts.second_only);
  } else {
    auto collect = [&](const ComparedPoint& side, std::int64_t& trials, std::int64_t& skids) {
      for (const auto& [trial, skid] : side.skids) {
        ++trials;
        if (skid) ++skids;
      }
    };
    collect(a, out.trials_a, out.skids_a);
    collect(b, out.trials_b, out.skids_b);
    out.skid_interval = analysis::newcombe_unpaired_difference(out.skids_a, out.trials_a,
                                                               out.skids_b, out.trials_b, z);
  }
  if (!out.measures_paired) {
    // Each point's own steady trials (its rows), or its aggregates (a summary's).
    auto steady_values = [&](const ComparedPoint& side, std::vector<std::vector<double>>& values) {
      for (const auto& [trial, result] : side.trials) {
        if (result.skid) continue;
        for (std::size_t f = 0; f < measure_count; ++f)
          values[f].push_back(result.*fields[f].member);
      }
    };
    steady_values(a, values_a);
    steady_values(b, values_b);
  }
  auto steady_count = [&](const ComparedPoint& side, const std::vector<double>& values) {
    return side.summary ? side.summary->steady_trials : static_cast<std::int64_t>(values.size());
  };
  out.steady = out.measures_paired
                   ? static_cast<std::int64_t>(values_a[0].size())
                   : std::min(steady_count(a, values_a[0]), steady_count(b, values_b[0]));
  for (std::size_t f = 0; f < measure_count; ++f) {
    const std::string name = fields[f].name;
    if (rows) {
      if (values_a[f].size() < 2 || values_b[f].size() < 2) continue;
      out.measures.push_back(
          {name, mean_of(values_a[f]), mean_of(values_b[f]),
           out.measures_paired
               ? analysis::paired_mean_difference(values_a[f], values_b[f], confidence)
               : analysis::welch_mean_difference(values_a[f], values_b[f], confidence)});
      continue;
    }
    auto moments = [&](const ComparedPoint& side, const std::vector<double>& values) {
      if (!side.summary) return analysis::sample_moments(values);
      const double sd = (*side.summary).*fields[f].sd;
      return analysis::SampleMoments{side.summary->steady_trials, (*side.summary).*fields[f].mean,
                                     sd * sd};
    };
    const analysis::SampleMoments ma = moments(a, values_a[f]), mb = moments(b, values_b[f]);
    if (ma.count < 2 || mb.count < 2) continue;
    out.measures.push_back(
        {name, ma.mean, mb.mean, analysis::welch_mean_difference(ma, mb, confidence)});
  }
  return out;
}

std::string PointComparison::skid_method() const {
  return paired ? "Newcombe paired hybrid score" : "Newcombe unpaired hybrid score";
}

std::string PointComparison::mean_method() const {
  if (measures_paired) return "paired t";
  return paired ? "Welch t (a summary keeps no per-trial values to pair)" : "Welch t";
}

}  // namespace bikeofc::cli
