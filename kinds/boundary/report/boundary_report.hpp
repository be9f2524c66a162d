#pragma once
// The boundary kind in the report layer (cli/report/report_kind.hpp): its boundaries' table
// (boundary_results.hpp), their figure in the plane (boundary_plot.hpp) and the dashboard's
// boundaries endpoint (boundary_report.cpp). It times its analyses as a stability experiment
// does (stability/report/stability_report.hpp) and shows its points as a trials experiment's
// (trials/report/trials_report.hpp).

#include "boundary/spec/boundary_spec.hpp"
#include "report_kind.hpp"
#include "stability/report/stability_report.hpp"
#include "trials/report/trials_report.hpp"

namespace bikeofc::cli {

template <>
struct ReportKind<spec::BoundaryComputation> {
  /// Its boundaries; --trials is refused.
  static void print_results(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                            const ResultsRequest& request, std::ostream& out);
  /// The traced boundaries in their plane.
  static void plot(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                   const PlotRequest& request);
  static constexpr bool kDifferences = true;
  static constexpr bool kComparesTrials = false;
  static DashboardPoints dashboard_points(storage::ResultStore& store,
                                          const storage::ExperimentRow& experiment) {
    return ReportKind<spec::TrialsComputation>::dashboard_points(store, experiment);
  }
  /// The boundaries as `results` prints them and the analysed points as `plot` draws them
  /// (dashboard_source.hpp).
  static constexpr const char* kDashboardView = "boundaries";
  static nlohmann::json dashboard_view(storage::ResultStore& store,
                                       const storage::ExperimentRow& experiment);
  static constexpr bool kResultsAreABudget = true;  // it stops where its boundaries close
  /// Its progress as `status`, `run` and `experiments` print it, from the "adaptive" object
  /// of its progress (storage/experiment_progress.hpp): "level 1/3: 0/1 traced".
  static std::string progress_text(const nlohmann::json& adaptive);
  static nlohmann::ordered_json store(const spec::BoundaryComputation&) { return nullptr; }
  /// One analysis, as a stability experiment's.
  static std::int64_t time_sample(const spec::ExperimentSpec& spec, const spec::SweepPoint& point) {
    return ReportKind<spec::StabilityComputation>::time_sample(spec, point);
  }
  static constexpr bool kHasTrials = false;
  static constexpr bool kListsItsPoints = false;  // its levels place its analyses
  static constexpr const char* kPythonTable = "boundaries";
  /// Its Experiment method's docstring (python/bikeofc/_database.py).
  static constexpr const char* kPythonDoc =
      "The traced boundaries of a \"kind\": \"boundary\" experiment (`results ID --format\n"
      "json`); polylines as lists of [x, y] lists.";
  static KindTable python_table(storage::ResultStore& store,
                                const storage::ExperimentRow& experiment);
};

}  // namespace bikeofc::cli
