#pragma once
// `bikeofc plot` for a "kind": "stability" experiment: a stability map.

#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// Two or more axes: a map of the growth rate over the first two (one panel per value of the
/// others), [W] Figs 11-13 style, with [W]'s five riders marked when the axes are rider
/// parameters; one axis: the growth rate against it. The growth rate is the PD rider's
/// rightmost root (continuous loop) or, for OFC, log(spectral radius) / h of the sampled loop;
/// below zero is stable. Writes `out` (.png or .svg).
void plot_stability_map(const storage::ExperimentRow& experiment,
                        const std::vector<storage::PointStabilityRow>& rows, const std::string& out,
                        const std::string& title);

}  // namespace bikeofc::cli
