#pragma once
// The stability kind in the store (storage_kind.hpp): its results are one stability row per
// point (stability_table.hpp), each one result done.

#include <string>
#include <vector>

#include "stability/spec/stability_spec.hpp"
#include "stability/storage/stability_table.hpp"
#include "storage_kind.hpp"

namespace bikeofc::storage::detail {

template <>
struct StorageKind<spec::StabilityComputation> : SweepProgress {
  static std::string failed_job_stored_sql() { return StabilityTable::failed_job_stored_sql(); }
  static std::vector<CheckList> check_lists() { return {}; }
};

}  // namespace bikeofc::storage::detail
