#include "bikeofc/storage/experiment_progress.hpp"

namespace bikeofc::storage {

nlohmann::json progress_json(const ExperimentRow& row) {
  nlohmann::json entry{{progress_key::id, row.id},
                       {progress_key::name, row.name},
                       {progress_key::status, to_string(row.status)},
                       {progress_key::kind, spec::kind_name(row.computation)},
                       {progress_key::results, spec::results_noun(row.computation)},
                       {progress_key::results_done, row.results_done},
                       {progress_key::results_total, row.results_total},
                       {progress_key::results_failed, row.results_failed},
                       {progress_key::created_at, row.created_at},
                       {progress_key::updated_at, row.updated_at}};
  if (!row.status_message.empty()) entry[progress_key::message] = row.status_message;
  return entry;
}

}  // namespace bikeofc::storage
