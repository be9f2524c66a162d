#pragma once
// `bikeofc results ID` for a "kind": "threshold" experiment: one row per threshold (a grid
// point's, or each edge of its window) from the thresholds table (docs/ADAPTIVE.md).

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// One threshold as `results ID --format json` prints it (a line each), shared with the
/// dashboard's thresholds endpoint: grid_point, the grid point's values by axis (null where
/// absent), stimulus, edge, status, estimate, interval_low, interval_high, credibility,
/// trials, skids, rounds, curve_threshold, curve_slope, curve_lapse.
nlohmann::ordered_json threshold_row_json(const storage::ExperimentRow& experiment,
                                          const storage::StoredThreshold& row);

/// The grid point's values, the edge, the estimate and its credible interval (stimulus
/// units), trials, skids, rounds, status and the fitted curve. `format`: table, csv or json.
void print_threshold_results(const storage::ExperimentRow& experiment,
                             const std::vector<storage::StoredThreshold>& rows,
                             const std::string& format, std::ostream& out);

}  // namespace bikeofc::cli
