#pragma once
// `bikeofc plot` for a "kind": "stability" experiment: a stability map.

#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

/// Two or more axes: a map of the spectral abscissa over the first two (one panel per value
/// of the others), [W] Figs 11-13 style, with [W]'s five riders marked (labels placed apart)
/// when the axes are rider parameters; one axis: the spectral abscissa against it. The
/// spectral abscissa [1/s] is the PD rider's continuous loop's (the database's
/// spectral_abscissa) or, for OFC, log(spectral_radius) / h of the sampled loop (the same
/// quantity for the loop the trials simulate); below zero is stable. The subtitle names the
/// fixed parameters and the colour range (rates beyond it saturate). Writes `out` (.png,
/// .pdf or .svg).
void plot_stability_map(const storage::ExperimentRow& experiment,
                        const std::vector<storage::PointStabilityRow>& rows, const std::string& out,
                        const std::string& title, const FigureOptions& figure);

}  // namespace bikeofc::cli
