// `bikeofc experiments [--db FILE] [--format table|json|jsonl]`: every experiment in the result
// database with its progress (a sweep's share done; an adaptive experiment's rounds and what
// converged) and its status as a reader sees it (interrupted when it was left running and no
// coordinator has the database open). Reads the database only (no DDS), opened read-only.

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "status_report.hpp"
#include "table_format.hpp"

namespace bikeofc::cli {
namespace {

struct ExperimentsOptions {
  std::string db = "bikeofc.db";
  std::string format = "table";
};

}  // namespace

void register_experiments_command(CLI::App& app) {
  auto options = std::make_shared<ExperimentsOptions>();
  CLI::App* command =
      app.add_subcommand("experiments", "List the experiments in a result database (no DDS)");
  command->add_option("--db", options->db, "Result database (opened read-only)")
      ->capture_default_str();
  add_format_option(*command, options->format, {"table"}, "an array, one object per experiment")
      ->capture_default_str();
  command->callback([options] {
    storage::ResultStore store(options->db, storage::OpenMode::read_only);
    const auto experiments = store.reported_experiments();
    if (is_json_format(options->format)) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& e : experiments) {
        nlohmann::json row = storage::progress_json(e);
        row["core_version"] = e.core_version;
        row["spec_hash"] = e.spec_hash;
        row["axes"] = e.axes;
        rows.push_back(std::move(row));
      }
      print_json_rows(rows, options->format, std::cout);
      return;
    }
    if (experiments.empty()) {
      std::cout << "no experiments in '" << options->db << "'\n";
      return;
    }
    Table table({{"id"},
                 {"name", Align::left},
                 {"status", Align::left},
                 {"done/total"},
                 {"of", Align::left},
                 {"progress", Align::left},
                 {"failed"},
                 {"created", Align::left},
                 {"updated", Align::left},
                 {"core", Align::left}});
    for (const auto& e : experiments) {
      // An adaptive experiment's total is a budget: its progress says how far it got.
      const std::string done =
          e.adaptive ? std::to_string(e.results_done)
                     : std::to_string(e.results_done) + "/" + std::to_string(e.results_total);
      table.add_row({std::to_string(e.id), e.name, std::string(storage::to_string(e.status)), done,
                     spec::results_noun(e.computation), progress_text(storage::progress_json(e)),
                     std::to_string(e.results_failed), e.created_at, e.updated_at, e.core_version});
    }
    table.print_aligned(std::cout);
  });
}

}  // namespace bikeofc::cli
