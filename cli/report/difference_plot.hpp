#pragma once
// `bikeofc plot ID --reference AXIS=VALUE`: the paired (or, without common random numbers,
// unpaired) differences of every point to its reference point, the point with AXIS = VALUE
// and the same values on every other axis, with their confidence intervals
// (point_comparison.hpp), against the experiment's first axis.

#include <optional>
#include <string>

#include "bikeofc/storage/result_store.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

struct DifferencePlotRequest {
  std::string reference;             // "AXIS=VALUE", as given on the command line
  std::string out;                   // .png, .pdf or .svg
  std::optional<std::string> title;  // unset: derived from the experiment; "" for none
  double confidence = 0.95;
  FigureOptions figure;
};

/// Draws the figure; a UsageError names a reference that does not fit the experiment.
void plot_differences(storage::ResultStore& store, const storage::ExperimentRow& experiment,
                      const DifferencePlotRequest& request);

}  // namespace bikeofc::cli
