#pragma once
// The boundary kind in the store (storage_kind.hpp): its results are stability rows, as a
// stability experiment's (stability_storage.hpp), and its traced boundaries are rows of their
// own (boundary_table.hpp), from which its progress is read.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "boundary/spec/boundary_spec.hpp"
#include "boundary/storage/boundary_table.hpp"
#include "stability/storage/stability_storage.hpp"
#include "storage_kind.hpp"

namespace bikeofc::storage::detail {

template <>
struct StorageKind<spec::BoundaryComputation> {
  static std::string failed_job_stored_sql() {
    return StorageKind<spec::StabilityComputation>::failed_job_stored_sql();
  }
  /// boundaries.status.
  static std::vector<CheckList> check_lists();
  /// Levels done (the most of one boundary) of its levels, its boundaries, and those traced.
  static std::optional<AdaptiveProgress> progress(Connection& db, std::int64_t schema_version,
                                                  const spec::BoundaryComputation& boundary,
                                                  const ExperimentRow& row);
  /// {"levels_done", "levels", "boundaries", "traced"}.
  static nlohmann::json progress_json(const AdaptiveProgress& progress);
};

}  // namespace bikeofc::storage::detail
