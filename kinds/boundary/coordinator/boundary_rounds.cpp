#include "boundary/coordinator/boundary_rounds.hpp"

#include <algorithm>
#include <stdexcept>

#include "bikeofc/analysis/boundary_tracing.hpp"
#include "bikeofc/core/stability_rate.hpp"

namespace bikeofc::coordinator {

BoundaryRounds::BoundaryRounds(std::int64_t experiment_id, const spec::ExperimentSpec& experiment)
    : experiment_id_(experiment_id) {
  const auto* computation = std::get_if<spec::BoundaryComputation>(&experiment.computation);
  if (computation == nullptr) throw std::invalid_argument("not a boundary experiment");
  computation_ = *computation;
  lattice_points_ = analysis::boundary_lattice_points(computation_.settings);
  const std::int64_t plane = lattice_points_ * lattice_points_;
  const std::int64_t grid_points = experiment.point_count() / plane;
  for (std::int64_t grid_point = 0; grid_point < grid_points; ++grid_point) {
    nlohmann::json values = experiment.point(grid_point * plane).values;
    values.erase(computation_.x);
    values.erase(computation_.y);
    storage::StoredBoundary row;
    row.experiment_id = experiment_id_;
    row.grid_point = grid_point;
    row.values = std::move(values);
    row.status = spec::BoundaryStatus::kTracing;
    row.lattice_points = lattice_points_;
    rows_.push_back(std::move(row));
  }
}

std::vector<Job> BoundaryRounds::advance(
    const std::vector<std::pair<std::int64_t, core::PointStability>>& stored) {
  std::vector<Job> jobs;
  const std::int64_t n = lattice_points_;
  for (storage::StoredBoundary& row : rows_) {
    const std::int64_t first_point = row.grid_point * n * n;
    const auto known = [&](analysis::LatticePoint p) -> std::optional<double> {
      const std::int64_t point = first_point + p.i * n + p.j;
      const auto found = std::lower_bound(
          stored.begin(), stored.end(), point,
          [](const auto& analysis, std::int64_t wanted) { return analysis.first < wanted; });
      if (found == stored.end() || found->first != point) return std::nullopt;
      return core::stability_rate(found->second);
    };
    const analysis::BoundaryTraceProgress progress = analysis::replay_boundary_trace(
        known, computation_.x_range, computation_.y_range, computation_.settings);
    for (const analysis::LatticePoint& p : progress.missing)
      jobs.push_back({experiment_id_, first_point + p.i * n + p.j, protocol::PointAnalysis{}});
    row.status = progress.complete() ? spec::BoundaryStatus::kDone : spec::BoundaryStatus::kTracing;
    row.level = progress.level;
    row.evaluations = static_cast<std::int64_t>(progress.traced.samples.size());
    row.polylines = progress.traced.polylines;
    // Of the finest lattice when traced; before, the share of the samples so far.
    const auto& samples = progress.traced.samples;
    if (progress.complete()) {
      const auto& lattice = progress.traced.lattice_stable;
      row.stable_fraction = static_cast<double>(std::count(lattice.begin(), lattice.end(), true)) /
                            static_cast<double>(lattice.size());
    } else {
      row.stable_fraction = samples.empty()
                                ? 0.0
                                : static_cast<double>(std::count_if(
                                      samples.begin(), samples.end(),
                                      [](const analysis::PlaneSample& s) { return s.stable; })) /
                                      static_cast<double>(samples.size());
    }
  }
  return jobs;
}

bool BoundaryRounds::done() const {
  return std::all_of(rows_.begin(), rows_.end(), [](const storage::StoredBoundary& row) {
    return row.status == spec::BoundaryStatus::kDone;
  });
}

}  // namespace bikeofc::coordinator
