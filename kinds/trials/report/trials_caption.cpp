#include "trials/report/trials_caption.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "conventions.hpp"

namespace bikeofc::cli {

std::string trials_caption(const storage::ExperimentRow& experiment,
                           const std::vector<storage::PointSummary>& points,
                           const FigureOptions& figure) {
  const nlohmann::json spec = nlohmann::json::parse(experiment.spec_json);
  const std::string model = spec.value("model", std::string("sdp"));
  const std::string x_axis = experiment.axes.empty() ? std::string() : experiment.axes.front();
  // Panel B: [W]'s balance metric where the model has one, with [W] Fig 10(a)'s values where
  // the x axis is the added steering actuation delay; else [M]'s measures.
  const bool balance = std::any_of(points.begin(), points.end(),
                                   [](const auto& p) { return p.balance_metric_trials > 0; });
  const bool wang_reference = balance && x_axis == "steering_actuation_delay";
  const std::int64_t trials = points.empty() ? 0 : points.front().trials;
  return figure_caption(
      {experiment.name, "model " + model, std::to_string(trials) + " trials per point",
       "A: trials with skid [%] with their Wilson 95% interval",
       balance ? "B: [W]'s balance metric BM (Eqs 11-12) [N m], mean ± sd over every trial, each "
                 "up to its end (skidded trials included up to the skid)"
               : "B: over the trials without skid, mean ± sd of the RMS combined-CoG lean angle "
                 "[rad] (solid, left axis) and of the maximum path curvature [1/m] (dashed, "
                 "right axis)",
       balance ? (wang_reference ? "black: [W] Fig 10(a), about 20 N m for most riders at no "
                                   "added delay and 30-60 N m at 230 ms (riders that balance)"
                                 : "")
               : "realism bounds: comfortable lean 0.2637 rad, skid curvature 0.3969 1/m"},
      conventions_line(experiment), figure);
}

}  // namespace bikeofc::cli
