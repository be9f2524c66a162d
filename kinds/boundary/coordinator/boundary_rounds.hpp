#pragma once
// The levels of a boundary experiment ("kind": "boundary", docs/ADAPTIVE.md). Each grid point
// (a point of the axes other than the plane) has one boundary, traced by
// analysis::replay_boundary_trace on the stored analyses alone: level 0 analyses the coarse
// grid, each further level the points of the cells it refines, which depend only on the
// levels before it. So the points analysed depend on the spec and the stored results alone,
// never on arrival order, worker count or restarts. The analysis of lattice point (i, j) of
// grid point g is an ordinary stability job at sweep point g n^2 + i n + j (n the lattice's
// points per axis).

#include <cstdint>
#include <utility>
#include <vector>

#include "bikeofc/coordinator/job_plan.hpp"
#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::coordinator {

class BoundaryRounds {
 public:
  /// `experiment` must be a boundary experiment.
  BoundaryRounds(std::int64_t experiment_id, const spec::ExperimentSpec& experiment);

  /// Replays every boundary on the stored analyses `stored` (sorted by point, as
  /// ResultStore::stored_analyses gives them) and returns the jobs of each one's current
  /// level's points not in `stored`. For a caller with none of the experiment's jobs queued,
  /// running or waiting to be stored, so that a level is published only once.
  std::vector<Job> advance(
      const std::vector<std::pair<std::int64_t, core::PointStability>>& stored);
  /// Every boundary traced to its last level.
  bool done() const;
  /// The boundaries as the store keeps them, from the analyses of the last advance.
  std::vector<storage::StoredBoundary> rows() const { return rows_; }

 private:
  std::int64_t experiment_id_;
  spec::BoundaryComputation computation_;
  std::int64_t lattice_points_;
  std::vector<storage::StoredBoundary> rows_;
};

}  // namespace bikeofc::coordinator
