#pragma once
// The point_summary view (schemas/results.sql): each point's aggregates over its stored
// trials, computed by the view that users query too, read by PointSummary's field list
// (below) of the view's columns.

#include <cstdint>
#include <tuple>
#include <vector>

#include "bikeofc/core/record_fields.hpp"
#include "bikeofc/storage/result_store.hpp"
#include "sqlite_connection.hpp"

namespace bikeofc::core {
// Every member but the balance metric's t interval, which needs Student's quantile and is
// computed by PointSummaryView::read.
template <>
struct RecordFields<storage::PointSummary> {
  using Record = storage::PointSummary;
  static constexpr std::tuple fields{
      RecordField{"point", &Record::point, "", "the sweep point"},
      RecordField{"values_json", &Record::values, "", "its swept values by axis name"},
      RecordField{"trials", &Record::trials, "", "trials stored"},
      RecordField{"skids", &Record::skids, "", "of which skidded"},
      RecordField{"skid_pct", &Record::skid_pct, "%", "skids per trial"},
      RecordField{"skid_ci_low", &Record::skid_ci_low, "%", "Wilson 95% interval, low end"},
      RecordField{"skid_ci_high", &Record::skid_ci_high, "%", "and its high end"},
      RecordField{"steady_trials", &Record::steady_trials, "", "trials without skid"},
      RecordField{"rms_cog_lean_mean", &Record::rms_cog_lean_mean, "rad", "over those"},
      RecordField{"rms_cog_lean_sd", &Record::rms_cog_lean_sd, "rad", "over those"},
      RecordField{"max_curvature_mean", &Record::max_curvature_mean, "1/m", "over those"},
      RecordField{"max_curvature_sd", &Record::max_curvature_sd, "1/m", "over those"},
      RecordField{"max_steer_rate_mean", &Record::max_steer_rate_mean, "rad/s", "over those"},
      RecordField{"balance_metric_trials", &Record::balance_metric_trials, "", "with a metric"},
      RecordField{"balance_metric_mean", &Record::balance_metric_mean, "N m", "over those"},
      RecordField{"balance_metric_sd", &Record::balance_metric_sd, "N m", "over those"},
  };
};
static_assert(field_count<storage::PointSummary> + 2 == member_count<storage::PointSummary>(),
              "every member of PointSummary is listed but the two computed by the store");
}  // namespace bikeofc::core

namespace bikeofc::storage::detail {

class PointSummaryView {
 public:
  PointSummaryView(Connection& db, std::int64_t schema_version)
      : db_(db), schema_version_(schema_version) {}
  /// ResultStore::point_summaries.
  std::vector<PointSummary> read(std::int64_t experiment_id);

 private:
  Connection& db_;
  std::int64_t schema_version_;
};

}  // namespace bikeofc::storage::detail
