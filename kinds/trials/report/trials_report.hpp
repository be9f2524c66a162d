#pragma once
// The trials kind in the report layer (cli/report/report_kind.hpp): per-point aggregates or
// trial rows (trials_results.cpp), the paper-style figure (trials_plot.cpp), the dashboard's
// per-point rows, and a sample of trials for `check`'s estimate (trials_report.cpp).

#include "report_kind.hpp"
#include "trials/spec/trials_spec.hpp"

namespace bikeofc::cli {

template <>
struct ReportKind<spec::TrialsComputation> {
  /// The per-point aggregates, or with --trials the trial rows (refused where the experiment
  /// stores summaries). Threshold experiments print their trials here too.
  static void print_results(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                            const ResultsRequest& request, std::ostream& out);
  /// [M]'s two panels (skids; lean and curvature, or [W]'s balance metric) against the first
  /// swept parameter, one series per combination of the others.
  static void plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                   const PlotRequest& request);
  static constexpr bool kDifferences = true;
  static constexpr bool kComparesTrials = true;
  /// The per-point aggregates and the figure's caption (threshold and boundary experiments
  /// show theirs so too).
  static DashboardPoints dashboard_points(storage::ResultStore& store,
                                          const storage::ExperimentRow& experiment);
  static constexpr const char* kDashboardView = nullptr;
  static constexpr bool kResultsAreABudget = false;
  /// "trials" or "summary".
  static nlohmann::ordered_json store(const spec::TrialsComputation& computation);
  /// A lane's width of trials at the point (the worker's batch).
  static std::int64_t time_sample(const spec::ExperimentSpec& spec, const spec::SweepPoint& point);
  static constexpr bool kHasTrials = true;
  static constexpr bool kListsItsPoints = true;
  static constexpr const char* kPythonTable = nullptr;
};

}  // namespace bikeofc::cli
