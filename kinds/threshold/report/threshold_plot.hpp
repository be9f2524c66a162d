#pragma once
// `bikeofc plot` for a "kind": "threshold" experiment: per grid point, the fitted
// psychometric curve of each threshold, its trials binned by stimulus level (the fraction
// that skid with its Wilson 95% interval), and the threshold with its credible interval at
// the target skid probability.

#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

/// The caption the figure is written with (FILE.txt beside it; the dashboard's too).
/// @pre `experiment` is a threshold experiment.
std::string threshold_caption(const storage::ExperimentRow& experiment,
                              const FigureOptions& figure);

/// One panel per grid point (two columns). Writes `out` (.png, .pdf or .svg).
void plot_thresholds(const storage::ExperimentRow& experiment,
                     const std::vector<storage::StoredThreshold>& thresholds,
                     const std::vector<storage::PointSummary>& points, const std::string& out,
                     const std::string& title, const FigureOptions& figure);

}  // namespace bikeofc::cli
