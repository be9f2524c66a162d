// The threshold kind in the store (threshold_storage.hpp).

#include "threshold/storage/threshold_storage.hpp"

#include <algorithm>

namespace bikeofc::storage::detail {

std::vector<CheckList> StorageKind<spec::ThresholdComputation>::check_lists() {
  using spec::ThresholdEdgeName, spec::ThresholdStatus;
  return {{"thresholds", "edge", {ThresholdEdgeName::kAll.begin(), ThresholdEdgeName::kAll.end()}},
          {"thresholds", "status", {ThresholdStatus::kAll.begin(), ThresholdStatus::kAll.end()}}};
}

std::optional<AdaptiveProgress> StorageKind<spec::ThresholdComputation>::progress(
    Connection& db, std::int64_t schema_version, const spec::ThresholdComputation& threshold,
    const ExperimentRow& row) {
  AdaptiveProgress progress;
  progress.rounds_limit =
      (threshold.trial_budget + threshold.round_size - 1) / threshold.round_size;
  progress.targets = row.results_total / std::max<std::int64_t>(threshold.trial_budget, 1);
  // None before its first round is planned, and no table before its schema version.
  if (schema_version >= kThresholdsSchemaVersion)
    ThresholdTable(db).read_progress(row.id, progress);
  return progress;
}

nlohmann::json StorageKind<spec::ThresholdComputation>::progress_json(const AdaptiveProgress& a) {
  return {{"rounds", a.rounds},
          {"rounds_limit", a.rounds_limit},
          {"thresholds", a.targets},
          {"converged", a.settled},
          {"budget_spent", a.budget_spent}};
}

}  // namespace bikeofc::storage::detail
