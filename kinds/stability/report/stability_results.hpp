#pragma once
// The per-point table of a "kind": "stability" experiment (`bikeofc results ID`).

#include <ostream>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// One row per point: its swept values, the sampled loop's spectral radius and verdict and,
/// for the PD rider, the continuous loop's rightmost root. `format`: table, csv or json.
void print_stability_results(const storage::ExperimentRow& experiment,
                             const std::vector<storage::PointStabilityRow>& rows,
                             const std::string& format, std::ostream& out);

}  // namespace bikeofc::cli
