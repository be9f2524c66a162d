#pragma once
// The SQLite result database (schemas/results.sql): experiments, sweep points, trials and
// the per-point aggregate views. WAL mode, a busy timeout, prepared statements only.
// One ResultStore per thread; several processes may open the same file.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bikeofc/core/point_stability.hpp"
#include "bikeofc/core/trial_result.hpp"
#include "bikeofc/core/trial_summary.hpp"
#include "bikeofc/spec/experiment_spec.hpp"
#include "bikeofc/storage/experiment_status.hpp"
#include "bikeofc/storage/storage_unavailable.hpp"

namespace bikeofc::storage {

/// How far a threshold or boundary experiment got, in its own terms: its results total is a
/// budget (a threshold's) or every lattice point (a boundary's), not what it will store.
struct AdaptiveProgress {
  // Threshold: the most rounds planned for one threshold; boundary: the most levels done of
  // one boundary (the coarse grid, then each refinement; the boundaries table's level, the
  // level it wants next).
  std::int64_t rounds = 0;
  // Threshold: the rounds its trial budget allows, ceil(trial_budget / round_size); boundary:
  // its levels in all, settings.levels + 1 (with the coarse grid).
  std::int64_t rounds_limit = 0;
  std::int64_t targets = 0;       // thresholds (grid points x 1, or 2 for a window), or boundaries
  std::int64_t settled = 0;       // thresholds converged, or boundaries traced
  std::int64_t budget_spent = 0;  // thresholds stopped by their budget (a boundary: 0)
  bool operator==(const AdaptiveProgress&) const = default;
};

struct ExperimentRow {
  std::int64_t id = 0;
  std::string name;
  ExperimentStatus status = ExperimentStatus::queued;
  std::string status_message;  // why it has its status (e.g. why it failed); often ""
  std::string spec_json;
  std::string spec_hash;
  std::string core_version;
  std::string created_at;  // ISO 8601 UTC
  std::string updated_at;
  spec::Computation computation;  // its kind, and trials per point for a trials experiment
  // In results of its kind (spec::results_noun: trials, or points analysed).
  std::int64_t results_total = 0;  // spec::ExperimentSpec::results_total()
  std::int64_t results_done = 0;   // rows actually stored (trials, or stability analyses)
  // Results of jobs that failed after all their attempts and are still missing; those that
  // a resumed run stored since are results_retried (failed_jobs keeps their history).
  std::int64_t results_failed = 0;
  std::int64_t results_retried = 0;
  std::vector<std::string> axes;  // swept parameter names in expansion order
  std::uint64_t seed = 0;
  std::optional<AdaptiveProgress> adaptive;  // of a threshold or boundary experiment
};

/// One point's stored stability analysis (a "kind": "stability" experiment).
struct StoredStability {
  std::int64_t experiment_id = 0;
  std::int64_t point = 0;
  core::PointStability stability;
  std::string worker;
  double run_seconds = 0.0;
  std::string core_version;
  std::string build_flags;
};

/// A point of a stability experiment with its swept values and, once stored, its analysis.
struct PointStabilityRow {
  std::int64_t point = 0;
  nlohmann::json values;
  std::optional<core::PointStability> stability;
};

struct StoredTrial {
  std::int64_t experiment_id = 0;
  std::int64_t point = 0;
  std::int64_t trial = 0;
  std::uint64_t seed = 0;
  core::TrialResult result;
  std::string worker;
  double run_seconds = 0.0;
  std::string core_version;
  std::string build_flags;
};

/// A summary block of a "store": "summary" experiment (core/trial_summary.hpp): a row of the
/// trial_blocks table.
struct StoredTrialBlock {
  std::int64_t experiment_id = 0;
  std::int64_t point = 0;
  core::TrialBlockSummary block;
  std::string worker;
  std::string core_version;
  std::string build_flags;
};

/// A job that failed for good: a row of the failed_jobs table (why a result is missing).
struct FailedJob {
  std::int64_t point = 0;
  std::int64_t first_trial = 0;  // trials [first_trial, first_trial + count); 0 and 1 for an
  std::int64_t count = 0;        // analysis of a stability point
  std::string error;
  std::string failed_at;
};

/// A stored trial's key and outcome: what a threshold experiment's rounds are planned from.
struct TrialOutcomeKey {
  std::int64_t point = 0;
  std::int64_t trial = 0;
  bool skid = false;
  bool operator==(const TrialOutcomeKey&) const = default;
};

/// One threshold of a "kind": "threshold" experiment: a row of the thresholds table
/// (schemas/results.sql, docs/ADAPTIVE.md). Stimulus units except curve_slope (per unit of
/// the edge's range).
struct StoredThreshold {
  std::int64_t experiment_id = 0;
  std::int64_t grid_point = 0;
  std::string edge;       // "single", "lower" or "upper"
  nlohmann::json values;  // the grid point's values by axis name (the stimulus not among them)
  std::string status;     // "running", "converged" or "budget_spent"
  double estimate = 0.0;
  double interval_low = 0.0;
  double interval_high = 0.0;
  double credibility = 0.0;
  std::int64_t trials = 0;
  std::int64_t skids = 0;
  std::int64_t rounds = 0;
  double curve_threshold = 0.0;
  double curve_slope = 0.0;
  double curve_lapse = 0.0;
  bool operator==(const StoredThreshold&) const = default;
};

/// One traced boundary of a "kind": "boundary" experiment: a row of the boundaries table
/// (schemas/results.sql, docs/ADAPTIVE.md). Coordinates in the plane parameters' units.
struct StoredBoundary {
  std::int64_t experiment_id = 0;
  std::int64_t grid_point = 0;
  nlohmann::json values;  // the grid point's values by axis name (the plane's not among them)
  std::string status;     // "tracing" or "done"
  std::int64_t level = 0;
  std::int64_t evaluations = 0;
  std::int64_t lattice_points = 0;
  double stable_fraction = 0.0;
  std::vector<std::vector<std::array<double, 2>>> polylines;
  bool operator==(const StoredBoundary&) const = default;
};

/// Aggregates of one sweep point over its stored trials, as [M] reports them: a row of the
/// point_summary view (schemas/results.sql), where they are computed.
struct PointSummary {
  std::int64_t point = 0;
  nlohmann::json values;  // swept values by axis name
  std::int64_t trials = 0;
  std::int64_t skids = 0;
  double skid_pct = 0.0;
  double skid_ci_low = 0.0;  // Wilson score 95% interval, in %; NaN when trials = 0
  double skid_ci_high = 0.0;
  // Over the trials without skid; NaN (null in JSON) when there are none.
  double rms_cog_lean_mean = 0.0, rms_cog_lean_sd = 0.0;
  double max_curvature_mean = 0.0, max_curvature_sd = 0.0;
  double max_steer_rate_mean = 0.0;
  std::int64_t steady_trials = 0;  // trials without skid (n of the means and sds)
  // [W]'s balance metric over every trial that has one (the bikebot's, each up to its end,
  // skids included): their count, mean, sd and the Student t 95% interval of the mean; NaN
  // (null in JSON) where there are too few (none for the mean, below 2 for the rest).
  std::int64_t balance_metric_trials = 0;
  double balance_metric_mean = 0.0, balance_metric_sd = 0.0;
  double balance_metric_ci_low = 0.0, balance_metric_ci_high = 0.0;
};

/// The schema version (PRAGMA user_version) this build writes. 2: points.delay_compensation;
/// 3: PD rider, stability; 4: experiments.status_message and the status 'accepting';
/// 5: points.point_json dropped; 6: schema_meta.compatible_version; 7: experiments count
/// results of their kind (results_total, results_done; no trials_per_point for a stability
/// experiment), readable by no older build; 8: points.model may be 'bikebot'; 9: the kind
/// 'threshold' and the thresholds table, readable by no older build; 10: the kind 'boundary'
/// and the boundaries table, readable by no older build; 11: trials.balance_metric and its
/// aggregates, written by no older build (its bikebot trials would lack it); 12: the
/// trial_blocks table of "store": "summary" experiments, read by no older build; 13: the trials'
/// provenance in the provenance table, the rows in trial_rows and `trials` a view of version
/// 12's columns, written by no older build. Older files (from
/// 3) are migrated when opened read-write and read as they are when opened read-only; newer ones
/// are opened when their compatible version is <= this one (storage/src/schema_migration.hpp).
inline constexpr int kResultSchemaVersion = 13;

/// create_experiment stores the points in transactions of at most this many rows, so that
/// other connections' writes (the coordinator's trials) interleave with a large experiment's.
inline constexpr std::int64_t kPointsPerTransaction = 2000;

/// Told after each transaction of points (points stored so far, points in all); returns false
/// to stop: create_experiment then removes what it stored and throws
/// ExperimentCreationStopped.
using PointProgress = std::function<bool(std::int64_t stored, std::int64_t total)>;

class ExperimentCreationStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a ResultStore opens its file.
enum class OpenMode {
  read_write,  // creates the file and the schema if needed
  read_only,   // the file must exist and hold a bikeofc database; nothing is ever written
};

class ResultStore {
 public:
  /// Every method that writes may throw StorageUnavailable (a full disk, an I/O error, a
  /// read-only file, a file deleted or replaced while open): its transaction is then rolled
  /// back whole, the file stays intact, and the same ResultStore works again once the cause
  /// is gone.

  /// Opens or creates the database and applies the schema. @throws std::runtime_error.
  explicit ResultStore(const std::string& path);
  /// As above with an open mode; read_only never creates or writes the file.
  /// @throws std::runtime_error if the file is missing (read_only; "result database 'FILE'
  ///         does not exist"), cannot be opened, or is not a bikeofc database of a schema
  ///         version this build reads (an older one from version 3, read as it is or migrated
  ///         when read_write; or a newer one compatible with kResultSchemaVersion).
  ResultStore(const std::string& path, OpenMode mode);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  /// Stores the experiment and all its sweep points; returns its id. The experiment row comes
  /// first, with status accepting; then its points (experiment.point(i)) in transactions of
  /// kPointsPerTransaction rows, so that the write lock is never held long; then the status
  /// becomes queued. Only then is the experiment acknowledged: one left accepting (a crash,
  /// a failed write) is never resumed, and discard_accepting() removes it. On an exception
  /// the partial experiment is removed if the disk allows it (else left accepting).
  /// @throws StorageUnavailable, ExperimentCreationStopped (progress returned false).
  std::int64_t create_experiment(const spec::ExperimentSpec& experiment,
                                 std::string_view core_version, const PointProgress& progress = {});
  /// Deletes every experiment left with status accepting, with its points (in transactions
  /// of kPointsPerTransaction rows); returns how many. For a coordinator's start, before it
  /// accepts anything: an experiment that another connection is accepting right now would be
  /// deleted too.
  std::int64_t discard_accepting();
  /// Stores a batch in one transaction; a trial already stored (same experiment, point,
  /// trial) is ignored. Returns the number of rows newly stored.
  /// Adds the newly stored rows to experiments.results_done in the same transaction, so that
  /// progress counts rows stored, never rows received.
  /// @throws std::runtime_error (and stores nothing of the batch) if a trial names an
  ///         experiment or point that does not exist.
  std::int64_t insert_trials(std::span<const StoredTrial> trials);
  /// As insert_trials, for the summary blocks of a "store": "summary" experiment: a block
  /// already stored (same experiment, point, first trial) is ignored. Returns the trials of
  /// the blocks newly stored, which are also added to results_done.
  std::int64_t insert_trial_blocks(std::span<const StoredTrialBlock> rows);
  /// The stored blocks of an experiment, by point then first trial; of one point only when
  /// `point` is given.
  std::vector<StoredTrialBlock> trial_blocks(std::int64_t experiment_id,
                                             std::optional<std::int64_t> point = std::nullopt);
  /// As insert_trials, for stability analyses: a point already analysed is ignored; each new
  /// row counts as one result done (a point analysed). Returns the rows newly stored.
  std::int64_t insert_stability(std::span<const StoredStability> rows);
  /// Every point of a stability experiment in index order, with its analysis if stored.
  std::vector<PointStabilityRow> point_stabilities(std::int64_t experiment_id);
  /// The stored analyses of a stability or boundary experiment, by point (no values: what a
  /// boundary's trace is replayed from).
  std::vector<std::pair<std::int64_t, core::PointStability>> stored_analyses(
      std::int64_t experiment_id);
  /// Records that trials [first_trial, first_trial + count) of a point failed for good (a
  /// stability job: first_trial 0, count 1, the point's analysis).
  void record_failed_job(std::int64_t experiment_id, std::int64_t point, std::int64_t first_trial,
                         std::int64_t count, std::string_view error);
  /// The failed jobs of an experiment whose results are still missing, by point and first
  /// trial (a job whose results a resumed run stored since stays in the table, as history).
  std::vector<FailedJob> failed_jobs(std::int64_t experiment_id);
  /// Sets the status and its message (replacing the previous message, "" clears it).
  /// @throws std::runtime_error for an unknown experiment.
  /// Counts one more coordinator start resuming the experiment (resume_attempts in
  /// schemas/results.sql) and returns the count, this one included.
  std::int64_t count_resume_attempt(std::int64_t experiment_id);
  /// The experiment's resumption got through: the count starts again from zero.
  void clear_resume_attempts(std::int64_t experiment_id);
  void set_status(std::int64_t experiment_id, ExperimentStatus status,
                  std::string_view message = "");

  /// The experiments with their stored status.
  std::vector<ExperimentRow> experiments();
  std::optional<ExperimentRow> experiment(std::int64_t id);
  /// As above with the status a reader shows (reported_status): interrupted for one stored
  /// running (or queued with results) while no coordinator has this database open.
  std::vector<ExperimentRow> reported_experiments();
  std::optional<ExperimentRow> reported_experiment(std::int64_t id);
  /// Whether a coordinator holds this database's DatabaseLock (true when that cannot be told).
  bool coordinator_open();
  /// "The same spec": the newest experiment (highest id) with this spec hash (spec::spec_hash,
  /// which leaves "$schema" out) and core version, whatever its status but accepting. What a
  /// spec submitted again is (already done, to continue, or new) is decided from it.
  std::optional<ExperimentRow> latest_experiment_with_hash(std::string_view spec_hash,
                                                           std::string_view core_version);
  /// What a spec stored again comes to ("resume, never redo": `bikeofc run SPEC` and a
  /// coordinator's submissions): `done` when the newest experiment of the spec is done (its
  /// results are the answer); else `unfinished`, the newest resumable one (continued); neither:
  /// a new experiment (none, or the newest was cancelled).
  struct SameSpec {
    std::optional<ExperimentRow> done;
    std::optional<ExperimentRow> unfinished;
  };
  SameSpec same_spec(std::string_view spec_hash, std::string_view core_version);
  /// For `bikeofc run SPEC` to resume rather than redo: the newest experiment (highest id)
  /// with this spec hash and core version whose status is queued, running or failed
  /// (is_resumable: e.g. failed for lack of disk space). Never one that is accepting (never
  /// acknowledged), done or cancelled.
  std::optional<ExperimentRow> unfinished_experiment_with_hash(std::string_view spec_hash,
                                                               std::string_view core_version);
  /// (point, trial) of every stored trial of an experiment, sorted (of a summary experiment,
  /// the trials of its stored blocks); for resuming a trials experiment.
  std::vector<std::pair<std::int64_t, std::int64_t>> stored_trial_keys(std::int64_t experiment_id);
  /// As above for the points in [point_begin, point_end) only, so that resuming a large
  /// experiment can go through its keys a range at a time.
  std::vector<std::pair<std::int64_t, std::int64_t>> stored_trial_keys(std::int64_t experiment_id,
                                                                       std::int64_t point_begin,
                                                                       std::int64_t point_end);
  /// The points in [point_begin, point_end) of a stability experiment whose analysis is
  /// stored, sorted; for resuming it.
  std::vector<std::int64_t> analysed_points(std::int64_t experiment_id, std::int64_t point_begin,
                                            std::int64_t point_end);
  /// Every point of the experiment in index order, also those without stored trials
  /// (trials = 0, NaN aggregates): the rows of the point_summary view.
  std::vector<PointSummary> point_summaries(std::int64_t experiment_id);
  /// (point, trial, skid) of every stored trial of an experiment, sorted by point and trial.
  std::vector<TrialOutcomeKey> trial_outcomes(std::int64_t experiment_id);
  /// The same of the trials stored after row `*after` (a trials rowid; 0: all of them),
  /// sorted likewise; `*after` becomes the last row read. Rows are stored with growing
  /// rowids, so a planner reads each round's trials once (ThresholdRounds).
  std::vector<TrialOutcomeKey> trial_outcomes_after(std::int64_t experiment_id,
                                                    std::int64_t* after);
  /// Writes the rows (each replacing the row of its experiment, grid point and edge) in one
  /// transaction.
  void store_thresholds(std::span<const StoredThreshold> rows);
  /// The thresholds of an experiment, by grid point then edge (lower before upper).
  std::vector<StoredThreshold> thresholds(std::int64_t experiment_id);
  /// Replaces the rows of these boundaries (one transaction).
  void store_boundaries(std::span<const StoredBoundary> rows);
  /// The boundaries of an experiment, by grid point.
  std::vector<StoredBoundary> boundaries(std::int64_t experiment_id);
  /// Raw rows, ordered by point then trial; of one point only when `point` is given.
  std::vector<StoredTrial> trials(std::int64_t experiment_id,
                                  std::optional<std::int64_t> point = std::nullopt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bikeofc::storage
