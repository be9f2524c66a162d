#pragma once
// The threshold kind in the store (storage_kind.hpp): its results are trial rows, as a trials
// experiment's (trials_storage.hpp), and its thresholds are rows of their own
// (threshold_table.hpp), from which its progress is read.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "storage_kind.hpp"
#include "threshold/spec/threshold_spec.hpp"
#include "threshold/storage/threshold_table.hpp"
#include "trials/storage/trials_storage.hpp"

namespace bikeofc::storage::detail {

template <>
struct StorageKind<spec::ThresholdComputation> {
  static std::string failed_job_stored_sql() {
    return StorageKind<spec::TrialsComputation>::failed_job_stored_sql();
  }
  /// thresholds.edge and thresholds.status.
  static std::vector<CheckList> check_lists();
  /// Rounds planned (the most of one threshold) of the rounds its trial budget allows, its
  /// thresholds, and those converged or out of budget.
  static std::optional<AdaptiveProgress> progress(Connection& db, std::int64_t schema_version,
                                                  const spec::ThresholdComputation& threshold,
                                                  const ExperimentRow& row);
  /// {"rounds", "rounds_limit", "thresholds", "converged", "budget_spent"}.
  static nlohmann::json progress_json(const AdaptiveProgress& progress);
};

}  // namespace bikeofc::storage::detail
