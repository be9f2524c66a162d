#pragma once
// A boundary experiment's traced boundaries (`bikeofc results` and `bikeofc plot`): per grid
// point its status, level, evaluations against the lattice it stands for, the share of the
// plane it classifies stable, and its polylines (JSON).

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "boundary/report/boundary_plot.hpp"

namespace bikeofc::cli {

/// One boundary as `results --format json` prints it (the dashboard serves the same rows).
nlohmann::ordered_json boundary_row_json(const storage::ExperimentRow& experiment,
                                         const storage::StoredBoundary& row);

void print_boundary_results(const storage::ExperimentRow& experiment,
                            const std::vector<storage::StoredBoundary>& rows,
                            const std::string& format, std::ostream& out);

/// The boundaries to draw: each grid point's polylines, named by its values, with the points
/// analysed for it (from `analyses`, ResultStore::stored_analyses).
std::vector<PlaneBoundary> plane_boundaries(
    const storage::ExperimentRow& experiment, const std::vector<storage::StoredBoundary>& rows,
    const std::vector<std::pair<std::int64_t, core::PointStability>>& analyses);

/// The boundary experiment's plane: its two parameters and their ranges.
PlaneAxes boundary_plane(const storage::ExperimentRow& experiment);

/// The caption of the boundaries' figure (FILE.txt beside it; the dashboard's too): the
/// traced boundaries, with the stability analyses they took and the fixed parameters.
std::string boundary_caption(const storage::ExperimentRow& experiment,
                             const std::vector<storage::StoredBoundary>& rows,
                             const FigureOptions& figure);

}  // namespace bikeofc::cli
