#pragma once
// The stability kind in the report layer (cli/report/report_kind.hpp): its analyses' table
// (stability_results.hpp), its stability map (stability_plot.hpp), and the dashboard's and
// Python's rows of them (stability_report.cpp). It has no trials.

#include "report_kind.hpp"
#include "stability/spec/stability_spec.hpp"

namespace bikeofc::cli {

template <>
struct ReportKind<spec::StabilityComputation> {
  /// Its analyses; --trials is refused.
  static void print_results(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                            const ResultsRequest& request, std::ostream& out);
  /// The stability map, with --boundary-of's maps' boundaries over it.
  static void plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                   const PlotRequest& request);
  static constexpr bool kDifferences = false;
  static constexpr bool kComparesTrials = false;
  /// Its analyses and the map's caption.
  static DashboardPoints dashboard_points(storage::ResultStore& store,
                                          const storage::ExperimentRow& experiment);
  static constexpr const char* kDashboardView = nullptr;
  static constexpr bool kResultsAreABudget = false;
  static nlohmann::ordered_json store(const spec::StabilityComputation&) { return nullptr; }
  /// One analysis of the point.
  static std::int64_t time_sample(const spec::ExperimentSpec& spec, const spec::SweepPoint& point);
  static constexpr bool kHasTrials = false;
  static constexpr bool kListsItsPoints = true;
  static constexpr const char* kPythonTable = "stability";
  /// Its Experiment method's docstring (python/bikeofc/_database.py).
  static constexpr const char* kPythonDoc =
      "The analyses of a \"kind\": \"stability\" experiment (`results ID --format json`).";
  static KindTable python_table(storage::ResultStore& store,
                                const storage::ExperimentRow& experiment);
};

}  // namespace bikeofc::cli
