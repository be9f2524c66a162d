// The boundary kind in the store (boundary_storage.hpp).

#include "boundary/storage/boundary_storage.hpp"

#include <algorithm>

namespace bikeofc::storage::detail {

std::vector<CheckList> StorageKind<spec::BoundaryComputation>::check_lists() {
  using spec::BoundaryStatus;
  return {{"boundaries", "status", {BoundaryStatus::kAll.begin(), BoundaryStatus::kAll.end()}}};
}

std::optional<AdaptiveProgress> StorageKind<spec::BoundaryComputation>::progress(
    Connection& db, std::int64_t schema_version, const spec::BoundaryComputation& boundary,
    const ExperimentRow& row) {
  AdaptiveProgress progress;
  progress.rounds_limit = boundary.settings.levels + 1;
  progress.targets = row.results_total / std::max<std::int64_t>(boundary.plane_points(), 1);
  // None before its first level is planned, and no table before its schema version.
  if (schema_version >= kBoundariesSchemaVersion) BoundaryTable(db).read_progress(row.id, progress);
  return progress;
}

nlohmann::json StorageKind<spec::BoundaryComputation>::progress_json(const AdaptiveProgress& a) {
  return {{"levels_done", a.rounds},
          {"levels", a.rounds_limit},
          {"boundaries", a.targets},
          {"traced", a.settled}};
}

}  // namespace bikeofc::storage::detail
