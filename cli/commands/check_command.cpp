// `bikeofc check SPEC [--workers N] [--no-estimate] [--format table|json|jsonl]`: what a spec
// asks for, without running it: per experiment its kind, sweep points, trials (or analyses),
// axes with their value counts and ranges, the submission limits it meets, and a run time
// estimated from a few sample trials (or analyses) timed here, at the sweep's first, middle
// and last points. Exit 2 with every error when the spec is invalid (as `run` and `submit`).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <vector>

#include "bikeofc/core/number_text.hpp"
#include "bikeofc/core/trial_summary.hpp"
#include "bikeofc/kinds/report_kinds.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

using core::with_thousands;
using nlohmann::ordered_json;

struct CheckOptions {
  std::string spec_path;
  int workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool estimate = true;
  std::string format = "table";
};

/// The points whose values are listed per axis; past it an axis shows its range only (the
/// points are computed on demand, never stored, and a sweep may have a million).
constexpr std::int64_t kPointsScanned = 200'000;

struct AxisSummary {
  std::string name;
  std::set<std::string> distinct;  // values as text (numbers and choices alike)
  double low = INFINITY, high = -INFINITY;
};

std::vector<AxisSummary> summarise_axes(const spec::ExperimentSpec& spec) {
  std::vector<AxisSummary> axes;
  for (const auto& name : spec.axes) axes.push_back({name, {}, INFINITY, -INFINITY});
  const std::int64_t points = spec.point_count();
  const std::int64_t scanned = std::min(points, kPointsScanned);
  for (std::int64_t i = 0; i < scanned; ++i) {
    // A sample spread over the sweep when it is larger than the scan.
    const std::int64_t index = scanned == points ? i : i * (points - 1) / (scanned - 1);
    const spec::SweepPoint point = spec.point(index);
    for (AxisSummary& axis : axes) {
      const nlohmann::json& value = point.values[axis.name];
      axis.distinct.insert(format_value(value));
      if (value.is_number()) {
        axis.low = std::min(axis.low, value.get<double>());
        axis.high = std::max(axis.high, value.get<double>());
      }
    }
  }
  return axes;
}

/// Seconds of one result (a trial, or an analysis) on one core, from the sweep's first,
/// middle and last points: a sample of its kind's work at each (ReportKind's time_sample: a
/// lane's width of trials, the worker's batch, or one analysis).
double seconds_per_result(const spec::ExperimentSpec& spec, std::int64_t& samples) {
  const std::int64_t points = spec.point_count();
  std::set<std::int64_t> sampled{0, points / 2, points - 1};
  double seconds = 0.0;
  samples = 0;
  for (const std::int64_t index : sampled) {
    const spec::SweepPoint point = spec.point(index);
    const auto start = std::chrono::steady_clock::now();
    samples += std::visit(
        [&]<class Kind>(const Kind&) { return ReportKind<Kind>::time_sample(spec, point); },
        spec.computation);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return seconds / static_cast<double>(std::max<std::int64_t>(samples, 1));
}

/// One limit of SpecLimits and the spec's value of it.
ordered_json limit(const char* name, std::int64_t value, std::int64_t bound) {
  return {{"limit", name}, {"value", value}, {"bound", bound}, {"within", value <= bound}};
}

ordered_json check_experiment(const spec::ExperimentSpec& spec, const spec::SpecLimits& limits,
                              const CheckOptions& options) {
  ordered_json row;
  row["name"] = spec.name;
  row["kind"] = spec::kind_name(spec.computation);
  row["points"] = spec.point_count();
  const auto trials = spec::trials_per_point(spec.computation);
  row["trials_per_point"] = trials ? ordered_json(*trials) : ordered_json(nullptr);
  row["results"] = spec::results_noun(spec.computation);
  row["results_total"] = spec.results_total();
  // Adaptive kinds stop early: their total is a budget.
  const bool budget =
      std::visit([]<class Kind>(const Kind&) { return ReportKind<Kind>::kResultsAreABudget; },
                 spec.computation);
  row["results_total_is_a_budget"] = budget;
  // What a trials experiment stores: rows, or summary blocks (null for the other kinds).
  row["store"] = std::visit(
      []<class Kind>(const Kind& computation) { return ReportKind<Kind>::store(computation); },
      spec.computation);
  row["seed"] = spec.seed;
  row["spec_hash"] = spec.hash;  // how `run` finds the experiment again to resume it
  ordered_json axes = ordered_json::array();
  for (const AxisSummary& axis : summarise_axes(spec)) {
    ordered_json entry{{"name", axis.name}, {"values", axis.distinct.size()}};
    entry["low"] = std::isfinite(axis.low) ? ordered_json(axis.low) : ordered_json(nullptr);
    entry["high"] = std::isfinite(axis.high) ? ordered_json(axis.high) : ordered_json(nullptr);
    axes.push_back(entry);
  }
  row["axes"] = axes;
  ordered_json checked = ordered_json::array();
  checked.push_back(limit("max_points", spec.point_count(), limits.max_points));
  checked.push_back(
      limit("max_results_per_experiment", spec.results_total(), limits.max_results_per_experiment));
  const core::TrialSettings& trial = spec.point(0).point.trial;
  checked.push_back(
      limit("max_intervals_per_trial",
            static_cast<std::int64_t>(std::ceil(trial.duration / trial.control_interval())),
            limits.max_intervals_per_trial));
  row["limits"] = checked;
  if (options.estimate) {
    std::int64_t samples = 0;
    const double each = seconds_per_result(spec, samples);
    const double total = each * static_cast<double>(spec.results_total());
    row["estimate"] = {{"seconds_per_result", each},
                       {"samples", samples},
                       {"core_seconds", total},
                       {"workers", options.workers},
                       {"seconds", total / options.workers},
                       {"at_most", budget}};
  }
  return row;
}

void print_check_table(const ordered_json& rows, std::ostream& out) {
  for (const auto& row : rows) {
    out << "experiment \"" << row["name"].get<std::string>()
        << "\": " << row["kind"].get<std::string>() << ", "
        << with_thousands(row["points"].get<std::int64_t>()) << " points";
    if (!row["trials_per_point"].is_null())
      out << " x " << row["trials_per_point"].get<std::int64_t>() << " trials";
    out << " = " << (row["results_total_is_a_budget"].get<bool>() ? "at most " : "")
        << with_thousands(row["results_total"].get<std::int64_t>()) << " "
        << row["results"].get<std::string>() << " (seed " << row["seed"].get<std::uint64_t>()
        << ")\n";
    if (row["store"] == spec::store_name(spec::TrialStore::summary))
      out << "  stored as summary blocks of " << core::kSummaryBlockTrials
          << " trials per point (\"store\": \"summary\"): no per-trial rows\n";
    for (const auto& axis : row["axes"]) {
      out << "  axis " << axis["name"].get<std::string>() << ": "
          << axis["values"].get<std::size_t>()
          << (axis["values"].get<std::size_t>() == 1 ? " value" : " values");
      if (!axis["low"].is_null())
        out << " from " << format_number(axis["low"].get<double>(), "%.6g") << " to "
            << format_number(axis["high"].get<double>(), "%.6g");
      out << "\n";
    }
    if (row["axes"].empty()) out << "  no swept axis: one point\n";
    out << "  limits:";
    const char* separator = " ";
    for (const auto& limit : row["limits"]) {
      out << separator << limit["limit"].get<std::string>() << " "
          << with_thousands(limit["value"].get<std::int64_t>()) << " of "
          << with_thousands(limit["bound"].get<std::int64_t>())
          << (limit["within"].get<bool>() ? "" : " (OVER)");
      separator = "; ";
    }
    out << "\n";
    if (row.contains("estimate")) {
      const auto& e = row["estimate"];
      const double seconds = e["seconds"].get<double>();
      out << "  estimated run time: " << (e["at_most"].get<bool>() ? "at most " : "about ")
          << (seconds < 1 ? std::string("under 1 s") : format_duration(seconds)) << " on "
          << e["workers"].get<int>() << (e["workers"].get<int>() == 1 ? " worker" : " workers")
          << " (" << format_duration(e["core_seconds"].get<double>()) << " of one core; "
          << format_number(1000.0 * e["seconds_per_result"].get<double>(), "%.3g") << " ms per "
          << (row["results"] == "trials" ? "trial" : "analysis") << ", timed here on "
          << e["samples"].get<std::int64_t>()
          << " at the first, middle and last points; `run` adds a few seconds to start its "
             "services)\n";
    }
  }
  out << "the spec is valid; `bikeofc run SPEC` runs it\n";
}

}  // namespace

void register_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand(
      "check",
      "Check a spec without running it: its points, trials, axes, kind, limits and an estimated "
      "run time");
  command
      ->add_option("SPEC", options->spec_path,
                   "Experiment spec (JSON; one experiment or {\"experiments\": [...]})")
      ->required();
  command
      ->add_option("--workers", options->workers,
                   "Workers (trial slots) the estimate divides by (default: hardware cores, as "
                   "`run`)")
      ->check(CLI::Range(1, 100000));
  command->add_flag("--no-estimate{false}", options->estimate,
                    "Skip timing the sample trials (analyses) for the run-time estimate");
  add_format_option(*command, options->format, {"table"}, "an array, one object per experiment");
  command->callback([options] {
    const spec::SpecLimits limits;
    const std::vector<spec::ExperimentSpec> specs =
        spec::parse_spec_text(read_spec_file(options->spec_path), limits);  // SpecInvalid: exit 2
    ordered_json rows = ordered_json::array();
    for (const auto& spec : specs) rows.push_back(check_experiment(spec, limits, *options));
    if (is_json_format(options->format)) {
      print_json_rows(std::vector<ordered_json>(rows.begin(), rows.end()), options->format,
                      std::cout);
      return;
    }
    print_check_table(rows, std::cout);
  });
}

}  // namespace bikeofc::cli
