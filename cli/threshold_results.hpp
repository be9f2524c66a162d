#pragma once
// `bikeofc results ID` for a "kind": "threshold" experiment: one row per threshold (a grid
// point's, or each edge of its window) from the thresholds table (docs/ADAPTIVE.md).

#include <ostream>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// The grid point's values, the edge, the estimate and its credible interval (stimulus
/// units), trials, skids, rounds, status and the fitted curve. `format`: table, csv or json.
void print_threshold_results(const storage::ExperimentRow& experiment,
                             const std::vector<storage::StoredThreshold>& rows,
                             const std::string& format, std::ostream& out);

}  // namespace bikeofc::cli
