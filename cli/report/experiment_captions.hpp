#pragma once
// What the captions of `bikeofc plot`'s figures share: the fixed parameters that the
// stability maps' and the boundaries' captions name. Each kind's figure has its caption beside
// it (kinds/<kind>/report/: trials_caption.hpp, stability_plot.hpp, threshold_plot.hpp,
// boundary_results.hpp): what the figure shows, its fixed facts and the conventions line
// (gnuplot.hpp's figure_caption), written beside the figure as FILE.txt; the dashboard gives
// the same text with an experiment's figure.

#include <string>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// "fixed: model M, NAME VALUE UNIT, ..., dt H s": the model, the spec's "parameters" that
/// are not swept, each with the parameter registry's unit, and its time step.
std::string fixed_parameters(const storage::ExperimentRow& experiment);

}  // namespace bikeofc::cli
