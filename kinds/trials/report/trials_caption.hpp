#pragma once
// The caption of a trials experiment's figure (`bikeofc plot`, FILE.txt beside it; the
// dashboard's too).

#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

/// Panel A's skids and panel B's measures ([M]'s, or [W]'s balance metric where the model has
/// one) against the first swept parameter, from the experiment's per-point rows.
std::string trials_caption(const storage::ExperimentRow& experiment,
                           const std::vector<storage::PointSummary>& points,
                           const FigureOptions& figure);

}  // namespace bikeofc::cli
