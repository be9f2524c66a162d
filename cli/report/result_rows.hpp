#pragma once
// One point of an experiment as `bikeofc results ID --format json` prints it (a line each);
// shared with the dashboard's per-point endpoint (dashboard_sources.hpp), so that its figure
// plots the numbers `results` prints.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bikeofc/storage/result_store.hpp"

namespace bikeofc::cli {

/// point, the swept values by axis (null where absent), trials, skids, skid_pct and its
/// Wilson 95% interval (skid_ci_low, skid_ci_high), steady_trials, and over the trials
/// without skid rms_cog_lean_mean/_sd, max_curvature_mean/_sd, max_steer_rate_mean, and over
/// every trial with [W]'s balance metric (the bikebot's, skids included) balance_metric_trials,
/// balance_metric_mean/_sd and its Student t 95% interval balance_metric_ci_low/_high (null
/// for NaN).
nlohmann::ordered_json point_summary_json(const std::vector<std::string>& axes,
                                          const storage::PointSummary& summary);

/// point, the swept values, analysed, and the fields of the sampled and (PD rider) the
/// continuous analysis (null before it is stored).
nlohmann::ordered_json point_stability_json(const std::vector<std::string>& axes,
                                            const storage::PointStabilityRow& row);

}  // namespace bikeofc::cli
