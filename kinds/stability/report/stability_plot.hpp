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
/// Another stability map over the same two axes whose stable-region boundary is drawn over
/// the figure, named by its experiment.
struct BoundaryOverlay {
  std::string name;
  std::vector<storage::PointStabilityRow> rows;
};

/// The caption the map is written with (FILE.txt beside it; the dashboard's too): the fixed
/// parameters with their units, the colour range of the data, the riders' rings and the
/// conventions line.
std::string stability_caption(const storage::ExperimentRow& experiment,
                              const std::vector<storage::PointStabilityRow>& rows,
                              const FigureOptions& figure);

/// With overlays (a single-panel map only), the map's own boundary is drawn too, solid, and
/// each overlay's in its own dash and colour, named in the legend.
void plot_stability_map(const storage::ExperimentRow& experiment,
                        const std::vector<storage::PointStabilityRow>& rows, const std::string& out,
                        const std::string& title, const FigureOptions& figure,
                        const std::vector<BoundaryOverlay>& overlays = {});

}  // namespace bikeofc::cli
