// `bikeofc results ID` of a trials experiment (and of a threshold experiment's --trials): the
// per-point aggregates as [M] reports them (% skid with its Wilson 95% interval; over the
// trials without skid, mean and sd of the RMS combined-CoG lean angle and of the maximum
// curvature), or with --trials the raw trial rows with their point's swept values.

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "bikeofc/core/trial_summary.hpp"
#include "conventions.hpp"
#include "failed_jobs_report.hpp"
#include "json_output.hpp"
#include "record_output.hpp"
#include "result_rows.hpp"
#include "table_format.hpp"
#include "trials/report/trials_report.hpp"
#include "usage_error.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::ordered_json;

std::string plus_minus(double mean, double sd) {
  if (std::isnan(mean)) return "-";
  return format_number(mean, "%.4g") + " ± " + format_number(sd, "%.2g");
}

void print_summaries(const storage::ExperimentRow& experiment,
                     const std::vector<storage::PointSummary>& summaries, const std::string& format,
                     std::ostream& out) {
  const std::vector<std::string>& axes = experiment.axes;
  if (is_json_format(format)) {
    std::vector<ordered_json> rows;
    for (const auto& s : summaries) rows.push_back(point_summary_json(axes, s));
    print_json_rows(rows, format, out);
    return;
  }
  if (format == "csv") {
    std::vector<TableColumn> columns = {{"point"}};
    for (const auto& axis : axes) columns.push_back({axis});
    for (const char* name :
         {"trials", "skids", "skid_pct", "skid_ci_low", "skid_ci_high", "steady_trials",
          "rms_cog_lean_mean", "rms_cog_lean_sd", "max_curvature_mean", "max_curvature_sd",
          "max_steer_rate_mean", "balance_metric_trials", "balance_metric_mean",
          "balance_metric_sd", "balance_metric_ci_low", "balance_metric_ci_high"}) {
      columns.push_back({name});
    }
    Table table(columns);
    for (const auto& s : summaries) {
      std::vector<std::string> cells = {std::to_string(s.point)};
      for (const auto& axis : axes)
        cells.push_back(s.values.contains(axis) ? exact_value(s.values[axis]) : "");
      for (std::int64_t n : {s.trials, s.skids}) cells.push_back(std::to_string(n));
      for (double v : {s.skid_pct, s.skid_ci_low, s.skid_ci_high}) cells.push_back(exact_number(v));
      cells.push_back(std::to_string(s.steady_trials));
      for (double v : {s.rms_cog_lean_mean, s.rms_cog_lean_sd, s.max_curvature_mean,
                       s.max_curvature_sd, s.max_steer_rate_mean}) {
        cells.push_back(exact_number(v));
      }
      cells.push_back(std::to_string(s.balance_metric_trials));
      for (double v : {s.balance_metric_mean, s.balance_metric_sd, s.balance_metric_ci_low,
                       s.balance_metric_ci_high}) {
        cells.push_back(exact_number(v));
      }
      table.add_row(std::move(cells));
    }
    table.print_csv(out);
    return;
  }
  out << "experiment " << experiment.id << " \"" << experiment.name
      << "\": " << storage::to_string(experiment.status) << ", " << experiment.results_done
      << " of " << experiment.results_total << " trials stored";
  out << failed_and_retried(experiment);
  if (spec::stores_summaries(experiment.computation)) {
    out << "\nstored as summary blocks of " << core::kSummaryBlockTrials
        << " trials (\"store\": \"summary\"): the aggregates are merged from them";
  }
  out << "\n" << conventions_line(experiment) << " (bikeofc conventions)\n\n";
  // [W]'s balance metric where the model has one (the bikebot): its column only then.
  const bool balance = std::any_of(summaries.begin(), summaries.end(),
                                   [](const auto& s) { return s.balance_metric_trials > 0; });
  std::vector<TableColumn> columns = {{"point"}};
  for (const auto& axis : axes) columns.push_back({axis});
  for (const char* name :
       {"trials", "skid %", "95% CI", "rms_cog_lean [rad]", "max_curvature [1/m]"}) {
    columns.push_back({name});
  }
  if (balance) columns.push_back({"BM [N m]"});
  Table table(columns);
  for (const auto& s : summaries) {
    std::vector<std::string> cells = {std::to_string(s.point)};
    for (const auto& axis : axes)
      cells.push_back(s.values.contains(axis) ? format_value(s.values[axis]) : "-");
    cells.push_back(std::to_string(s.trials));
    cells.push_back(format_number(s.skid_pct, "%.1f"));
    cells.push_back(std::isnan(s.skid_ci_low) ? "-"
                                              : "[" + format_number(s.skid_ci_low, "%.1f") + ", " +
                                                    format_number(s.skid_ci_high, "%.1f") + "]");
    cells.push_back(plus_minus(s.rms_cog_lean_mean, s.rms_cog_lean_sd));
    cells.push_back(plus_minus(s.max_curvature_mean, s.max_curvature_sd));
    if (balance) cells.push_back(plus_minus(s.balance_metric_mean, s.balance_metric_sd));
    table.add_row(std::move(cells));
  }
  table.print_aligned(out);
  out << "\nskid %: of all trials, with its Wilson 95% interval; rms_cog_lean and max_curvature: "
         "mean ± sd over the trials without skid.\n";
  if (balance) {
    out << "BM: [W]'s balance metric (Eqs 11-12), mean ± sd over every trial, each up to its end "
           "(a skid included); --format csv adds its 95% t interval.\n";
  }
}

/// The trial rows, each with its point's swept values (one column or key per axis, as in
/// the per-point output), so that a trial file stands on its own.
void print_trials(const storage::ExperimentRow& experiment,
                  const std::vector<storage::StoredTrial>& trials,
                  const std::vector<storage::PointSummary>& points, const std::string& format,
                  std::ostream& out) {
  const std::vector<std::string>& axes = experiment.axes;
  std::map<std::int64_t, const nlohmann::json*> values;
  for (const auto& p : points) values[p.point] = &p.values;
  auto value_of = [&](std::int64_t point, const std::string& axis) -> const nlohmann::json* {
    const auto found = values.find(point);
    if (found == values.end() || !found->second->contains(axis)) return nullptr;
    return &(*found->second)[axis];
  };
  if (is_json_format(format)) {
    std::vector<ordered_json> rows;
    for (const auto& t : trials) {
      ordered_json row;
      row["point"] = t.point;
      for (const auto& axis : axes) {
        const nlohmann::json* value = value_of(t.point, axis);
        row[axis] = value ? ordered_json(*value) : ordered_json(nullptr);
      }
      row["trial"] = t.trial;
      row["seed"] = t.seed;
      add_json_fields(row, std::optional(t.result));
      row["worker"] = t.worker;
      row["run_seconds"] = json_number(t.run_seconds);
      row["core_version"] = t.core_version;
      rows.push_back(std::move(row));
    }
    print_json_rows(rows, format, out);
    return;
  }
  const bool csv = format == "csv";
  std::vector<TableColumn> columns{{"point"}};
  for (const auto& axis : axes) columns.push_back({axis});
  columns.insert(columns.end(), {{"trial"}, {"seed"}});
  add_columns<core::TrialResult>(columns);
  columns.insert(columns.end(), {{"worker", Align::left}, {"run_seconds"}});
  Table table(std::move(columns));
  for (const auto& t : trials) {
    std::vector<std::string> cells{std::to_string(t.point)};
    for (const auto& axis : axes) {
      const nlohmann::json* value = value_of(t.point, axis);
      cells.push_back(value ? (csv ? exact_value(*value) : format_value(*value))
                            : (csv ? "" : "-"));
    }
    cells.push_back(std::to_string(t.trial));
    cells.push_back(std::to_string(t.seed));
    add_cells(cells, std::optional(t.result), csv);
    cells.push_back(t.worker);
    cells.push_back(csv ? exact_number(t.run_seconds) : format_number(t.run_seconds, "%.3f"));
    table.add_row(std::move(cells));
  }
  if (csv) {
    table.print_csv(out);
  } else {
    table.print_aligned(out);
  }
}

}  // namespace

void ReportKind<spec::TrialsComputation>::print_results(storage::ResultStore& store,
                                                        const storage::ExperimentRow& experiment,
                                                        const ResultsRequest& request,
                                                        std::ostream& out) {
  if (request.trials && spec::stores_summaries(experiment.computation)) {
    throw UsageError("--trials: experiment " + std::to_string(request.id) +
                     " stores summaries (\"store\": \"summary\": per point, blocks of " +
                     std::to_string(core::kSummaryBlockTrials) +
                     " trials as sufficient statistics); it has no per-trial rows. `bikeofc "
                     "results " +
                     std::to_string(request.id) + "` gives its points");
  }
  if (request.trials) {
    print_trials(experiment, store.trials(request.id), store.point_summaries(request.id),
                 request.format, out);
  } else {
    print_summaries(experiment, store.point_summaries(request.id), request.format, out);
  }
}

}  // namespace bikeofc::cli
