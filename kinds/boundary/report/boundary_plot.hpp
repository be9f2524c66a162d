#pragma once
// Traced stable-region boundaries drawn in their plane (gnuplot): each boundary's polylines,
// named in the legend when there are several, and, for a single one, the points evaluated,
// coloured stable or unstable. Used by `bikeofc boundary --out` and by `bikeofc plot` of a
// boundary experiment.

#include <array>
#include <string>
#include <vector>

#include "bikeofc/analysis/boundary_tracing.hpp"
#include "gnuplot.hpp"

namespace bikeofc::cli {

struct PlaneBoundary {
  std::string name;                            // the legend's entry; "" for "boundary"
  std::vector<analysis::PlaneSample> samples;  // drawn when it is the only boundary
  std::vector<std::vector<std::array<double, 2>>> polylines;
};

struct PlaneAxes {
  std::string x, y;  // parameter names
  analysis::PlaneRange x_range, y_range;
};

/// Draws the boundaries into `out` under a short `title` ("" for none); `caption` (gnuplot.hpp's
/// figure_caption) is written beside it and, with --caption, drawn under it.
void plot_boundaries(const PlaneAxes& axes, const std::vector<PlaneBoundary>& boundaries,
                     const std::string& out, const std::string& title, const std::string& caption,
                     const FigureOptions& figure);

}  // namespace bikeofc::cli
