// `bikeofc results ID [--db FILE] [--format table|csv|json] [--trials]`: an experiment's
// results as its kind reports them (ReportKind's print_results, kinds/<kind>/report/): of a
// trials experiment the per-point aggregates as [M] reports them, or with --trials the raw
// trial rows; of a stability experiment its analyses, of a threshold experiment its
// thresholds, of a boundary experiment its boundaries; below the table, why jobs failed
// (failed_jobs). Reads the database only (no DDS), opened read-only so that a mistyped --db
// never creates a file.

#include <iostream>
#include <memory>

#include "bikeofc/kinds/report_kinds.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
#include "failed_jobs_report.hpp"
#include "json_output.hpp"

namespace bikeofc::cli {
namespace {

struct ResultsOptions {
  std::int64_t id = 0;
  std::string db = "bikeofc.db";
  std::string format = "table";
  bool trials = false;
};

}  // namespace

void register_results_command(CLI::App& app) {
  auto options = std::make_shared<ResultsOptions>();
  CLI::App* command = app.add_subcommand(
      "results", "Per-point aggregated results of an experiment (from the database; no DDS)");
  command->add_option("id", options->id, "Experiment id (see `bikeofc experiments`)")->required();
  command->add_option("--db", options->db, "Result database (opened read-only)")
      ->capture_default_str();
  add_format_option(*command, options->format, {"table", "csv"},
                    "an array, one object per point (per trial with --trials)")
      ->capture_default_str();
  command->add_flag("--trials", options->trials, "One row per trial instead of per point");
  command->callback([options] {
    storage::ResultStore store(options->db, storage::OpenMode::read_only);
    const auto experiment = store.reported_experiment(options->id);
    if (!experiment) {
      throw UsageError("no experiment " + std::to_string(options->id) + " in '" + options->db +
                       "' (see `bikeofc experiments --db " + options->db + "`)");
    }
    const ResultsRequest request{options->id, options->format, options->trials};
    std::visit(
        [&]<class Kind>(const Kind&) {
          ReportKind<Kind>::print_results(store, *experiment, request, std::cout);
        },
        experiment->computation);
    // Why results are missing, under the table (CSV and JSON stay one record per line).
    if (options->format == "table" && experiment->results_failed > 0) {
      std::cout << "\n";
      print_failed_jobs(options->id, spec::results_noun(experiment->computation),
                        store.failed_jobs(options->id), std::cout);
    }
  });
}

}  // namespace bikeofc::cli
