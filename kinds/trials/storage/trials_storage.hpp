#pragma once
// The trials kind in the store (storage_kind.hpp): its results are trial rows
// (trial_row_table.hpp), or the summary blocks of a "store": "summary" experiment
// (trial_block_table.hpp), each counted into results_done as it is stored.

#include <string>
#include <vector>

#include "storage_kind.hpp"
#include "trials/spec/trials_spec.hpp"
#include "trials/storage/trial_block_table.hpp"
#include "trials/storage/trial_row_table.hpp"

namespace bikeofc::storage::detail {

template <>
struct StorageKind<spec::TrialsComputation> : SweepProgress {
  static std::string failed_job_stored_sql() { return TrialRowTable::failed_job_stored_sql(); }
  static std::vector<CheckList> check_lists() { return {}; }
};

}  // namespace bikeofc::storage::detail
