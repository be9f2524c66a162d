// `bikeofc results ID [--db FILE] [--format table|csv|json] [--trials]`: the per-point
// aggregates of one experiment as [M] reports them (% skid with its Wilson 95% interval;
// over the trials without skid, mean and sd of the RMS combined-CoG lean angle and of the
// maximum curvature), or with --trials the raw trial rows. Reads the database only (no DDS),
// opened read-only so that a mistyped --db never creates a file.

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
#include "stability_results.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using nlohmann::ordered_json;

struct ResultsOptions {
  std::int64_t id = 0;
  std::string db = "bikeofc.db";
  std::string format = "table";
  bool trials = false;
};

std::string plus_minus(double mean, double sd) {
  if (std::isnan(mean)) return "-";
  return format_number(mean, "%.4g") + " ± " + format_number(sd, "%.2g");
}

void print_summaries(const storage::ExperimentRow& experiment,
                     const std::vector<storage::PointSummary>& summaries, const std::string& format,
                     std::ostream& out) {
  const std::vector<std::string>& axes = experiment.axes;
  if (format == "json") {
    for (const auto& s : summaries) {
      ordered_json row;
      row["point"] = s.point;
      for (const auto& axis : axes) row[axis] = s.values.contains(axis) ? s.values[axis] : nullptr;
      row["trials"] = s.trials;
      row["skids"] = s.skids;
      row["skid_pct"] = json_number(s.skid_pct);
      row["skid_ci_low"] = json_number(s.skid_ci_low);
      row["skid_ci_high"] = json_number(s.skid_ci_high);
      row["steady_trials"] = s.steady_trials;
      row["rms_cog_lean_mean"] = json_number(s.rms_cog_lean_mean);
      row["rms_cog_lean_sd"] = json_number(s.rms_cog_lean_sd);
      row["max_curvature_mean"] = json_number(s.max_curvature_mean);
      row["max_curvature_sd"] = json_number(s.max_curvature_sd);
      row["max_steer_rate_mean"] = json_number(s.max_steer_rate_mean);
      out << row.dump() << '\n';
    }
    return;
  }
  if (format == "csv") {
    std::vector<TableColumn> columns = {{"point"}};
    for (const auto& axis : axes) columns.push_back({axis});
    for (const char* name : {"trials", "skids", "skid_pct", "skid_ci_low", "skid_ci_high",
                             "steady_trials", "rms_cog_lean_mean", "rms_cog_lean_sd",
                             "max_curvature_mean", "max_curvature_sd", "max_steer_rate_mean"}) {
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
      table.add_row(std::move(cells));
    }
    table.print_csv(out);
    return;
  }
  out << "experiment " << experiment.id << " \"" << experiment.name << "\": " << storage::to_string(experiment.status)
      << ", " << experiment.trials_done << " of " << experiment.trials_total << " trials stored";
  if (experiment.trials_failed > 0) out << ", " << experiment.trials_failed << " failed";
  out << "\n\n";
  std::vector<TableColumn> columns = {{"point"}};
  for (const auto& axis : axes) columns.push_back({axis});
  for (const char* name :
       {"trials", "skid %", "95% CI", "rms_cog_lean [rad]", "max_curvature [1/m]"}) {
    columns.push_back({name});
  }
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
    table.add_row(std::move(cells));
  }
  table.print_aligned(out);
  out << "\nskid %: of all trials, with its Wilson 95% interval; rms_cog_lean and max_curvature: "
         "mean ± sd over the trials without skid.\n";
}

void print_trials(const storage::ExperimentRow& experiment,
                  const std::vector<storage::StoredTrial>& trials, const std::string& format,
                  std::ostream& out) {
  (void)experiment;
  if (format == "json") {
    for (const auto& t : trials) {
      ordered_json row;
      row["point"] = t.point;
      row["trial"] = t.trial;
      row["seed"] = t.seed;
      row["skid"] = t.result.skid;
      row["fell"] = t.result.fell;
      row["skid_time"] =
          t.result.skid_time < 0 ? ordered_json(nullptr) : json_number(t.result.skid_time);
      row["rms_cog_lean"] = json_number(t.result.rms_cog_lean);
      row["max_curvature"] = json_number(t.result.max_curvature);
      row["max_steer_rate"] = json_number(t.result.max_steer_rate);
      row["rms_steer"] = json_number(t.result.rms_steer);
      row["rms_upper_lean"] = json_number(t.result.rms_upper_lean);
      row["intervals"] = t.result.intervals;
      row["worker"] = t.worker;
      row["run_seconds"] = json_number(t.run_seconds);
      row["core_version"] = t.core_version;
      out << row.dump() << '\n';
    }
    return;
  }
  const bool csv = format == "csv";
  auto number = [&](double v, const char* printf_format) {
    return csv ? exact_number(v) : format_number(v, printf_format);
  };
  Table table({{"point"},
               {"trial"},
               {"seed"},
               {"skid"},
               {"fell"},
               {"skid_time"},
               {"rms_cog_lean"},
               {"max_curvature"},
               {"max_steer_rate"},
               {"rms_steer"},
               {"rms_upper_lean"},
               {"intervals"},
               {"worker", Align::left},
               {"run_seconds"}});
  for (const auto& t : trials) {
    table.add_row({std::to_string(t.point), std::to_string(t.trial), std::to_string(t.seed),
                   t.result.skid ? "1" : "0", t.result.fell ? "1" : "0",
                   t.result.skid_time < 0 ? (csv ? "" : "-") : number(t.result.skid_time, "%.2f"),
                   number(t.result.rms_cog_lean, "%.5g"), number(t.result.max_curvature, "%.5g"),
                   number(t.result.max_steer_rate, "%.5g"), number(t.result.rms_steer, "%.5g"),
                   number(t.result.rms_upper_lean, "%.5g"), std::to_string(t.result.intervals),
                   t.worker, number(t.run_seconds, "%.3f")});
  }
  if (csv) {
    table.print_csv(out);
  } else {
    table.print_aligned(out);
  }
}

}  // namespace

void register_results_command(CLI::App& app) {
  auto options = std::make_shared<ResultsOptions>();
  CLI::App* command = app.add_subcommand(
      "results", "Per-point aggregated results of an experiment (from the database; no DDS)");
  command->add_option("id", options->id, "Experiment id (see `bikeofc experiments`)")->required();
  command->add_option("--db", options->db, "Result database (opened read-only)")
      ->capture_default_str();
  command->add_option("--format", options->format, "table, csv, or json (one object per line)")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  command->add_flag("--trials", options->trials, "One row per trial instead of per point");
  command->callback([options] {
    storage::ResultStore store(options->db, storage::OpenMode::read_only);
    const auto experiment = store.experiment(options->id);
    if (!experiment) {
      throw std::runtime_error("no experiment " + std::to_string(options->id) + " in '" +
                               options->db + "' (see `bikeofc experiments --db " + options->db +
                               "`)");
    }
    if (experiment->kind == "stability") {
      if (options->trials) throw UsageError("--trials: experiment " + std::to_string(options->id) +
                                            " is a stability experiment; it has no trials");
      print_stability_results(*experiment, store.point_stabilities(options->id), options->format, std::cout);
    } else if (options->trials) {
      print_trials(*experiment, store.trials(options->id), options->format, std::cout);
    } else {
      print_summaries(*experiment, store.point_summaries(options->id), options->format, std::cout);
    }
  });
}

}  // namespace bikeofc::cli
