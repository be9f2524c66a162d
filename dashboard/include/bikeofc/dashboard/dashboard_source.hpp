#pragma once
// What the dashboard shows, from wherever it comes: a result database read-only, or a live
// coordinator and its database (cli/commands/dashboard_sources.hpp). The server calls one
// method at a time (it holds a lock), so a source needs no locking of its own.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikeofc::dashboard {

class DashboardSource {
 public:
  virtual ~DashboardSource() = default;

  /// The experiments as `bikeofc status --format json` prints them: one object each, with
  /// progress, rate, eta_seconds and workers (null where the source does not know them).
  virtual nlohmann::json experiments() = 0;
  /// The workers as `bikeofc workers --format json` gives them (host, slots, current jobs,
  /// state), or null when the source does not know them (a database alone).
  virtual nlohmann::json workers() = 0;
  /// {"failed_jobs": [...], "stuck_jobs": [...] or null}: jobs that failed for good, with
  /// their experiment and error, and jobs near or past their deadline (coordinator only).
  virtual nlohmann::json failures() = 0;
  /// {"experiment": {id, name, kind, results, axes}, "points": [...], "caption": "..."}: the
  /// per-point rows as `bikeofc results ID --format json` prints them and the caption `bikeofc
  /// plot ID` writes beside its figure (a source may leave it out); nullopt for an unknown
  /// experiment.
  virtual std::optional<nlohmann::json> points(std::int64_t experiment_id) = 0;
  /// The views of their own that experiments of some kinds have, each served at
  /// /api/experiments/ID/<view>: of a threshold experiment "thresholds" ({"experiment": {...,
  /// "threshold": its stimulus axis, target and edges}, "thresholds": [...], "levels": [...],
  /// "curves": [...], "caption": "..."}: the thresholds as `bikeofc results ID --format json`
  /// prints them, the trials binned by level, the fitted curves as `bikeofc plot` draws them
  /// and its caption), of a boundary experiment "boundaries" ({"experiment": {..., "boundary":
  /// its plane (x, y, their ranges and units)}, "boundaries": [...], "samples": [...],
  /// "caption": "..."}: the boundaries as `results` prints them, the analysed points as `plot`
  /// draws them (grid_point, x, y, stable) and its caption). The command line's sources take
  /// them from the kinds' reports (kinds/<kind>/report/, docs/KINDS.md).
  virtual std::vector<std::string> kind_views() const = 0;
  /// The view `view` (one of kind_views()) of an experiment; nullopt for an unknown
  /// experiment.
  /// @throws std::invalid_argument for an experiment of a kind without that view.
  virtual std::optional<nlohmann::json> kind_view(const std::string& view,
                                                  std::int64_t experiment_id) = 0;
  /// {"experiment": {progress keys, "axes", "core_version", "seed"}, "spec": the stored spec,
  /// "conventions": the line every results header and figure names them in}: what the
  /// experiment's page shows above its figures; nullopt for an unknown experiment. The
  /// default (a source that keeps no specs) throws std::runtime_error (503).
  virtual std::optional<nlohmann::json> about(std::int64_t /*experiment_id*/) {
    throw std::runtime_error("this dashboard's source keeps no experiment specs");
  }
  /// The experiment's results as `bikeofc results ID --format csv` prints them, byte for byte;
  /// nullopt for an unknown experiment. The default throws std::runtime_error (503).
  virtual std::optional<std::string> results_csv(std::int64_t /*experiment_id*/) {
    throw std::runtime_error("this dashboard's source has no results to download");
  }
  /// Why cancel is refused (a database alone is read-only); nullopt when it is allowed.
  virtual std::optional<std::string> read_only_reason() const = 0;
  /// Cancels a running experiment: the coordinator's reply.
  /// @throws std::invalid_argument for an experiment that is unknown or not running.
  virtual nlohmann::json cancel(std::int64_t experiment_id) = 0;
};

}  // namespace bikeofc::dashboard
