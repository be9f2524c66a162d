#pragma once
// The report layer's kind template (docs/KINDS.md, "The report layer"): what `results`,
// `plot`, `check`, `compare`, the dashboard and the Python module do differently per kind.
// Each kind specialises ReportKind for its computation in its folder,
// kinds/<kind>/report/<kind>_report.hpp; the generic code includes the generated
// "bikeofc/kinds/report_kinds.hpp" (all of them) and dispatches with std::visit on
// spec::Computation, or iterates them with spec::for_each_kind.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

/// What `bikeofc results ID` was asked for.
struct ResultsRequest {
  std::int64_t id = 0;
  std::string format = "table";
  bool trials = false;  // --trials
};

/// What `bikeofc plot ID` was asked for (its kind's figure; --reference is drawn elsewhere).
struct PlotRequest {
  std::int64_t id = 0;
  std::string db;
  std::string out;                          // the figure's file
  std::string title;                        // "" for none
  std::vector<std::int64_t> boundaries_of;  // --boundary-of (a stability map's overlays)
  FigureOptions figure;
};

/// The dashboard's per-point rows (`results ID --format json`'s) and the figure's caption.
struct DashboardPoints {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  std::string caption;
};

/// A kind's rows as a table of the Python module (`results ID --format json`'s rows), and a
/// row of the same shape for its columns when there are none.
struct KindTable {
  std::vector<nlohmann::ordered_json> rows;
  nlohmann::ordered_json shape;
};

/// Specialised by each kind, for its computation type, with (all static):
///   void print_results(storage::ResultStore&, const storage::ExperimentRow&,
///                      const ResultsRequest&, std::ostream&)
///       `results`: its table (or CSV, JSON), refusing the flags it has no rows for;
///   void plot(storage::ResultStore&, const storage::ExperimentRow&, const PlotRequest&)
///       `plot`: writes its figure to request.out;
///   bool kDifferences           `plot --reference` takes differences between its trials;
///   bool kComparesTrials        `compare` compares its points' trials;
///   DashboardPoints dashboard_points(storage::ResultStore&, const storage::ExperimentRow&)
///       the dashboard's /points;
///   const char* kDashboardView  the name of its own dashboard endpoint, /ID/<name>, or
///       nullptr; where there is one, nlohmann::json dashboard_view(storage::ResultStore&,
///       const storage::ExperimentRow&) answers it;
///   bool kResultsAreABudget     `check`: its results total is a budget it may stop short of;
///       where it is (an adaptive kind), std::string progress_text(const nlohmann::json&
///       adaptive) is its progress in its own terms (`status`, `run`, `experiments`), from
///       the "adaptive" object of its progress JSON;
///   nlohmann::ordered_json store(const Computation&)  `check`'s "store" (null for none);
///   std::int64_t time_sample(const spec::ExperimentSpec&, const spec::SweepPoint&)  `check`'s
///       estimate: computes one sample of the kind's work at the point and returns how many
///       results it computed;
///   bool kHasTrials             Python's points() and trials() read it;
///   bool kListsItsPoints        Python's point_parameters() lists its points (the spec's
///       expansion is its points);
///   const char* kPythonTable    the Python module's method of its own rows, or nullptr;
///       where there is one, KindTable python_table(storage::ResultStore&,
///       const storage::ExperimentRow&) gives them, and const char* kPythonDoc is the
///       docstring of bikeofc.Experiment's method of that name.
template <class Computation>
struct ReportKind;

/// `results --trials` of a kind without trials: the refusal, naming the kind.
[[noreturn]] void refuse_trials_flag(std::int64_t id, std::string_view kind);

}  // namespace bikeofc::cli
