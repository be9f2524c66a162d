#pragma once
// The captions of `bikeofc plot`'s figures of a trials and of a boundary experiment (and the
// fixed parameters the stability maps' caption names too): what the figure shows, its fixed
// facts and the conventions line (gnuplot.hpp's figure_caption),
// written beside the figure as FILE.txt. The dashboard gives the same text with an
// experiment's figure (the stability and threshold figures' captions: stability_plot.hpp,
// threshold_plot.hpp).

#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

/// "fixed: model M, NAME VALUE UNIT, ..., dt H s": the model, the spec's "parameters" that
/// are not swept, each with the parameter registry's unit, and its time step.
std::string fixed_parameters(const storage::ExperimentRow& experiment);

/// Panel A's skids and panel B's measures ([M]'s, or [W]'s balance metric where the model has
/// one) against the first swept parameter, from the experiment's per-point rows.
std::string trials_caption(const storage::ExperimentRow& experiment,
                           const std::vector<storage::PointSummary>& points,
                           const FigureOptions& figure);

/// The traced boundaries, with the stability analyses they took and the fixed parameters.
std::string boundary_caption(const storage::ExperimentRow& experiment,
                             const std::vector<storage::StoredBoundary>& rows,
                             const FigureOptions& figure);

}  // namespace bikeofc::cli
