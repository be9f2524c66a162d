#pragma once
// The threshold kind in the report layer (cli/report/report_kind.hpp): its thresholds' table
// (threshold_results.hpp), its fitted curves (threshold_plot.hpp, threshold_figure.hpp) and
// the dashboard's thresholds endpoint (threshold_report.cpp). Its trials are reported as a
// trials experiment's are (trials/report/trials_report.hpp).

#include "report_kind.hpp"
#include "threshold/spec/threshold_spec.hpp"
#include "trials/report/trials_report.hpp"

namespace bikeofc::cli {

template <>
struct ReportKind<spec::ThresholdComputation> {
  using Trials = ReportKind<spec::TrialsComputation>;
  /// Its thresholds; with --trials its trials, as a trials experiment's.
  static void print_results(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                            const ResultsRequest& request, std::ostream& out);
  /// Per grid point its fitted curves and binned trials.
  static void plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                   const PlotRequest& request);
  static constexpr bool kDifferences = true;
  static constexpr bool kComparesTrials = false;
  /// Its trials' per-point rows, as a trials experiment's.
  static DashboardPoints dashboard_points(storage::ResultStore& store,
                                          const storage::ExperimentRow& experiment) {
    return Trials::dashboard_points(store, experiment);
  }
  /// The thresholds as `results` prints them, the trials binned by level and the fitted
  /// curves as `plot` draws them (dashboard_source.hpp).
  static constexpr const char* kDashboardView = "thresholds";
  static nlohmann::json dashboard_view(storage::ResultStore& store,
                                       const storage::ExperimentRow& experiment);
  static constexpr bool kResultsAreABudget = true;  // it stops when its thresholds converge
  /// Its progress as `status`, `run` and `experiments` print it, from the "adaptive" object
  /// of its progress (storage/experiment_progress.hpp): "round 3: 1/2 converged, ...".
  static std::string progress_text(const nlohmann::json& adaptive);
  static nlohmann::ordered_json store(const spec::ThresholdComputation&) { return nullptr; }
  /// Trials, as a trials experiment's.
  static std::int64_t time_sample(const spec::ExperimentSpec& spec, const spec::SweepPoint& point) {
    return Trials::time_sample(spec, point);
  }
  static constexpr bool kHasTrials = true;
  static constexpr bool kListsItsPoints = false;  // its rounds place its trials
  static constexpr const char* kPythonTable = "thresholds";
  /// Its Experiment method's docstring (python/bikeofc/_database.py).
  static constexpr const char* kPythonDoc =
      "The thresholds of a \"kind\": \"threshold\" experiment (`results ID --format json`).";
  static KindTable python_table(storage::ResultStore& store,
                                const storage::ExperimentRow& experiment);
};

}  // namespace bikeofc::cli
