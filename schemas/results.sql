-- The bikeofc result database (SQLite 3.35+; storage/ embeds this file at build time).
-- ResultStore applies it to a new database; its last statements stamp the schema version
-- (PRAGMA user_version = 13) and the compatible version (schema_meta). An older database
-- (version 3 or later) is migrated forward in one transaction, and a newer one is opened if
-- its compatible version is not newer than this build's (storage/src/schema_migration.hpp).
-- Connections use WAL mode, a busy timeout and foreign keys (set per connection).
-- Each list of names in a CHECK, CHECK (column IN (@<table>.<column>@)), is written in by storage
-- from the names C++ spells (storage/src/check_lists.cpp: the kinds, the models, the
-- statuses), so that each list exists once; a file whose list lacks a name of this build's is
-- widened when opened read-write, with no migration step of its own.

-- One row per submitted experiment. spec_json is the spec as submitted; spec_hash the FNV-1a
-- 64-bit hex hash of its canonical dump; axes_json the swept parameter names in expansion
-- order (first varies slowest in a grid). What it computes at each point (spec/computation.hpp)
-- is kind: 'trials' (trials_per_point of them), 'stability' (one analysis, no trials:
-- trials_per_point is NULL) or 'threshold' (trials placed round by round, docs/ADAPTIVE.md;
-- trials_per_point NULL; version 9) or 'boundary' (points analysed as a stability experiment's,
-- only those a boundary trace asks for; version 10). results_total is what the experiment stores (points x trials, or
-- its points), results_done is kept equal to the rows stored (of the trials table, or of the
-- stability table). (Version 7 made them results rather than trials.)
-- status: storage::ExperimentStatus; 'accepting' while its points are being stored (never
-- acknowledged: such rows are discarded after a crash). Readers show 'running' (or 'queued'
-- with results) as interrupted while no coordinator has the file open; that is never stored. status_message says why, mostly why
-- it failed (e.g. a full disk); '' when there is nothing to say. (Version 4 added both.)
CREATE TABLE IF NOT EXISTS experiments (
  id               INTEGER PRIMARY KEY,
  name             TEXT    NOT NULL,
  status           TEXT    NOT NULL DEFAULT 'queued'
                     CHECK (status IN (@experiments.status@)),
  status_message   TEXT    NOT NULL DEFAULT '',
  spec_json        TEXT    NOT NULL,
  spec_hash        TEXT    NOT NULL,
  core_version     TEXT    NOT NULL,
  axes_json        TEXT    NOT NULL DEFAULT '[]',
  seed             INTEGER NOT NULL,
  kind             TEXT    NOT NULL DEFAULT 'trials' CHECK (kind IN (@experiments.kind@)),
  trials_per_point INTEGER CHECK (CASE kind
                                    WHEN 'trials' THEN trials_per_point IS NOT NULL
                                                       AND trials_per_point >= 1
                                    ELSE trials_per_point IS NULL END),
  results_total    INTEGER NOT NULL CHECK (results_total >= 0),
  results_done     INTEGER NOT NULL DEFAULT 0,
  created_at       TEXT    NOT NULL,  -- ISO 8601 UTC, e.g. 2026-01-31T12:00:00.000Z
  updated_at       TEXT    NOT NULL
);
CREATE INDEX IF NOT EXISTS experiments_by_hash ON experiments (spec_hash);

-- One row per sweep point: the resolved parameter values as columns (one per point parameter
-- of the spec; enum-like options as TEXT; noise is the common amplitude of noise_steer,
-- noise_hip and noise_sensor, NULL when they differ; subject [W]'s rider whose values the
-- point has, or 'custom') and values_json the swept values by axis
-- name. The resolved point a job carries is not stored again: the experiment's spec_json
-- gives it (spec::ExperimentSpec::point), and a copy made the points of a million-point
-- sweep 4.7 GB (schema version 5 dropped it).
CREATE TABLE IF NOT EXISTS points (
  experiment_id   INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  point           INTEGER NOT NULL CHECK (point >= 0),
  values_json     TEXT    NOT NULL,
  model           TEXT    NOT NULL CHECK (model IN (@points.model@)),
  -- @point_parameter_columns@: one per point parameter of core's parameter registry, in its
  -- order (REAL for numbers, INTEGER for integers, TEXT for choices), written in here by
  -- storage (storage/src/results_schema.cpp) and added to an existing database that lacks one.
  PRIMARY KEY (experiment_id, point)
) WITHOUT ROWID;

-- Who computed a batch of trial rows, with what build, and when they were stored (version
-- 13): one row per worker and stored batch (a transaction of the coordinator's), which
-- its rows in trial_rows name, so that a row carries 8 bytes of provenance instead of some
-- 150 of text (storing is the coordinator's cost per row at fleet scale: README, "What bounds
-- a coordinator"). worker is the worker's id (host/pid), core_version and build_flags those
-- of the core that ran the trials (core/build_info.hpp), stored_at the batch's UTC time.
CREATE TABLE IF NOT EXISTS provenance (
  id            INTEGER PRIMARY KEY,
  worker        TEXT NOT NULL,
  core_version  TEXT NOT NULL,
  build_flags   TEXT NOT NULL,
  stored_at     TEXT NOT NULL
);

-- One row per trial, stored once: a result that arrives twice is ignored (INSERT ... ON
-- CONFLICT DO NOTHING on the primary key). skid and fell are 0/1; skid_time is NULL when
-- there was no skid; balance_metric ([W]'s BM, version 11) is NULL except on the bikebot; a
-- non-finite result value is stored as NULL. seed is the experiment's seed (the same in every
-- row of an experiment), its 64-bit value as a signed integer (two's complement); a trial's
-- random numbers are keyed by (seed, point, trial), or (seed, trial) with common random
-- numbers (core::TrialKey), so a trial has no seed of its own. run_seconds is the trial's own
-- CPU time on its worker; the rest of its provenance is its batch's row of provenance.
-- Read trials through the `trials` view below, which has the columns of version 12's table;
-- trial_rows is the table itself (rowid order is storing order).
CREATE TABLE IF NOT EXISTS trial_rows (
  experiment_id  INTEGER NOT NULL,
  point          INTEGER NOT NULL,
  trial          INTEGER NOT NULL CHECK (trial >= 0),
  seed           INTEGER NOT NULL,
  skid           INTEGER NOT NULL CHECK (skid IN (0, 1)),
  fell           INTEGER NOT NULL CHECK (fell IN (0, 1)),
  skid_time      REAL,              -- [s]
  rms_cog_lean   REAL,              -- [rad] RMS of the combined CoG lean angle
  max_curvature  REAL,              -- [1/m]
  max_steer_rate REAL,              -- [rad/s]
  rms_steer      REAL,              -- [rad]
  rms_upper_lean REAL,              -- [rad]
  balance_metric REAL,              -- [N m] [W]'s BM (the bikebot's trials; version 11)
  intervals      INTEGER NOT NULL,  -- control intervals simulated
  run_seconds    REAL    NOT NULL,
  provenance_id  INTEGER NOT NULL,  -- provenance (id)
  PRIMARY KEY (experiment_id, point, trial)
);
-- A rowid table (rows are appended; only the key index takes the scattered inserts): about
-- twice the ingest rate of WITHOUT ROWID for these rows. No foreign keys: SQLite's check of
-- each row's point and provenance took 15% of a stored row's coordinator CPU. ResultStore
-- checks each point a batch names once, in the batch's transaction, and makes the provenance
-- rows it names in the same transaction (storage/src/known_trial_points.hpp,
-- result_provenance.hpp); this trigger deletes a point's trials with it, as ON DELETE CASCADE
-- would (a deleted experiment's points go by their own cascade, and their trials with them).
-- Provenance rows are never deleted: one deleted by hand hides its trials from the view.
CREATE TRIGGER IF NOT EXISTS points_delete_trials AFTER DELETE ON points
BEGIN
  DELETE FROM trial_rows WHERE experiment_id = OLD.experiment_id AND point = OLD.point;
END;

-- The trials with their provenance, in version 12's columns (that version's table of this
-- name): what queries read. It has no rowid and takes no writes: rows are deleted by hand
-- from trial_rows (and counted: trial_rows_count_delete).
CREATE VIEW IF NOT EXISTS trials AS
SELECT r.experiment_id, r.point, r.trial, r.seed, r.skid, r.fell, r.skid_time, r.rms_cog_lean,
       r.max_curvature, r.max_steer_rate, r.rms_steer, r.rms_upper_lean, r.balance_metric,
       r.intervals, p.worker, r.run_seconds, p.core_version, p.build_flags, p.stored_at
FROM trial_rows r JOIN provenance p ON p.id = r.provenance_id;

-- "store": "summary" experiments (version 12): per point, each block of 64 trials
-- [first_trial, first_trial + trials) as sufficient statistics instead of its trial rows
-- (core/include/bikeofc/core/trial_summary.hpp): exact counts and outcome bitmaps (bit k of
-- skid_bits: trial first_trial + k skidded; fell_bits likewise, a subset; each the 64-bit word
-- as SQLite's signed integer), and per measure its count, mean, centred sum of squares m2,
-- min and max over its set: skid_time over the skidded trials, balance_metric over every
-- trial that has one (the bikebot's), the others over the trials without skid. Blocks are
-- aligned to trial indices, so a point's rows are the same whatever its jobs were.
CREATE TABLE IF NOT EXISTS trial_blocks (
  experiment_id  INTEGER NOT NULL,
  point          INTEGER NOT NULL,
  first_trial    INTEGER NOT NULL CHECK (first_trial >= 0),
  trials         INTEGER NOT NULL CHECK (trials >= 1),
  skids          INTEGER NOT NULL CHECK (skids BETWEEN 0 AND trials),
  falls          INTEGER NOT NULL CHECK (falls BETWEEN 0 AND skids),
  skid_bits      INTEGER NOT NULL,
  fell_bits      INTEGER NOT NULL,
  skid_time_count INTEGER NOT NULL, skid_time_mean REAL NOT NULL, skid_time_m2 REAL NOT NULL,
  skid_time_min REAL NOT NULL, skid_time_max REAL NOT NULL,
  rms_cog_lean_count INTEGER NOT NULL, rms_cog_lean_mean REAL NOT NULL, rms_cog_lean_m2 REAL NOT NULL,
  rms_cog_lean_min REAL NOT NULL, rms_cog_lean_max REAL NOT NULL,
  max_curvature_count INTEGER NOT NULL, max_curvature_mean REAL NOT NULL, max_curvature_m2 REAL NOT NULL,
  max_curvature_min REAL NOT NULL, max_curvature_max REAL NOT NULL,
  max_steer_rate_count INTEGER NOT NULL, max_steer_rate_mean REAL NOT NULL, max_steer_rate_m2 REAL NOT NULL,
  max_steer_rate_min REAL NOT NULL, max_steer_rate_max REAL NOT NULL,
  rms_steer_count INTEGER NOT NULL, rms_steer_mean REAL NOT NULL, rms_steer_m2 REAL NOT NULL,
  rms_steer_min REAL NOT NULL, rms_steer_max REAL NOT NULL,
  rms_upper_lean_count INTEGER NOT NULL, rms_upper_lean_mean REAL NOT NULL, rms_upper_lean_m2 REAL NOT NULL,
  rms_upper_lean_min REAL NOT NULL, rms_upper_lean_max REAL NOT NULL,
  balance_metric_count INTEGER NOT NULL, balance_metric_mean REAL NOT NULL, balance_metric_m2 REAL NOT NULL,
  balance_metric_min REAL NOT NULL, balance_metric_max REAL NOT NULL,
  worker         TEXT    NOT NULL,
  run_seconds    REAL    NOT NULL,
  core_version   TEXT    NOT NULL,
  build_flags    TEXT    NOT NULL,
  stored_at      TEXT    NOT NULL,
  PRIMARY KEY (experiment_id, point, first_trial),
  FOREIGN KEY (experiment_id, point) REFERENCES points (experiment_id, point) ON DELETE CASCADE
) WITHOUT ROWID;

-- One row per point of a "kind": "stability" experiment: core::point_stability, the linear
-- stability of the point's delayed closed loop (MODEL.md section 5), stored once.
--   spectral_radius, stable, dimension, control_interval: the sampled loop that the trials
--     simulate (delays in whole intervals), with its delay lines as one linear system;
--   spectral_abscissa, rightmost_frequency, continuous_stable, residual: the PD rider's
--     continuous-time loop (rightmost characteristic root; NULL for OFC points).
CREATE TABLE IF NOT EXISTS stability (
  experiment_id       INTEGER NOT NULL,
  point               INTEGER NOT NULL,
  spectral_radius     REAL,
  stable              INTEGER NOT NULL CHECK (stable IN (0, 1)),
  dimension           INTEGER NOT NULL,
  control_interval    REAL    NOT NULL,  -- [s]
  spectral_abscissa   REAL,              -- [1/s]
  rightmost_frequency REAL,              -- [rad/s]
  continuous_stable   INTEGER CHECK (continuous_stable IN (0, 1)),
  residual            REAL,
  worker              TEXT    NOT NULL,
  run_seconds         REAL    NOT NULL,
  core_version        TEXT    NOT NULL,
  build_flags         TEXT    NOT NULL,
  stored_at           TEXT    NOT NULL,
  PRIMARY KEY (experiment_id, point),
  FOREIGN KEY (experiment_id, point) REFERENCES points (experiment_id, point) ON DELETE CASCADE
);

-- ResultStore adds each batch's newly stored rows (trials or analyses) to
-- experiments.results_done in the batch's transaction (cheaper than a per-row trigger); a
-- deletion by hand is counted here.
CREATE TRIGGER IF NOT EXISTS stability_count_delete AFTER DELETE ON stability
BEGIN
  UPDATE experiments SET results_done = results_done - 1 WHERE id = OLD.experiment_id;
END;

CREATE TRIGGER IF NOT EXISTS trial_rows_count_delete AFTER DELETE ON trial_rows
BEGIN
  UPDATE experiments SET results_done = results_done - 1 WHERE id = OLD.experiment_id;
END;

-- Jobs that failed on workers after every retry: trials [first_trial, first_trial + count)
-- of a point, or (a stability experiment) the point's analysis as first_trial 0 and count 1,
-- with the last worker's error. Recorded once per job; count is the job's results. A job
-- whose results a resumed run stored since stays, as history: ResultStore counts it as
-- retried, not failed.
CREATE TABLE IF NOT EXISTS failed_jobs (
  experiment_id INTEGER NOT NULL,
  point         INTEGER NOT NULL,
  first_trial   INTEGER NOT NULL CHECK (first_trial >= 0),
  count         INTEGER NOT NULL CHECK (count >= 1),
  error         TEXT    NOT NULL,
  failed_at     TEXT    NOT NULL,
  PRIMARY KEY (experiment_id, point, first_trial),
  FOREIGN KEY (experiment_id, point) REFERENCES points (experiment_id, point) ON DELETE CASCADE
) WITHOUT ROWID;

-- resume_attempts (experiment_id, attempts, last_at): how many coordinator starts in a row
-- have resumed an adaptive experiment without getting through the resumption (its first
-- round planned, or its first results stored), for the crash-loop breaker
-- (coordinator_service.cpp). Created when first needed (ResultStore::count_resume_attempt),
-- so that files of this schema version made before it need no migration.

-- One row per threshold of a "kind": "threshold" experiment (docs/ADAPTIVE.md; version 9):
-- grid_point indexes the points of the axes other than the stimulus (the sweep point of its
-- stimulus level l is grid_point x levels + l), values_json their values by axis name; edge
-- 'single' (one-sided) or 'lower' / 'upper' (a window's falling and rising edge). estimate is
-- the posterior median and interval_low / interval_high the equal-tailed credible interval,
-- in stimulus units; the fitted curve has curve_threshold (stimulus units), curve_slope (per
-- unit of the edge's range) and curve_lapse. Rewritten as each round is stored; status
-- 'running' until its interval is narrow enough ('converged') or its trial budget is spent
-- ('budget_spent').
CREATE TABLE IF NOT EXISTS thresholds (
  experiment_id   INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  grid_point      INTEGER NOT NULL CHECK (grid_point >= 0),
  edge            TEXT    NOT NULL CHECK (edge IN (@thresholds.edge@)),
  values_json     TEXT    NOT NULL,
  status          TEXT    NOT NULL CHECK (status IN (@thresholds.status@)),
  estimate        REAL    NOT NULL,
  interval_low    REAL    NOT NULL,
  interval_high   REAL    NOT NULL,
  credibility     REAL    NOT NULL,
  trials          INTEGER NOT NULL CHECK (trials >= 0),
  skids           INTEGER NOT NULL CHECK (skids >= 0),
  rounds          INTEGER NOT NULL CHECK (rounds >= 0),
  curve_threshold REAL    NOT NULL,
  curve_slope     REAL    NOT NULL,
  curve_lapse     REAL    NOT NULL,
  PRIMARY KEY (experiment_id, grid_point, edge)
) WITHOUT ROWID;

-- One row per traced boundary of a "kind": "boundary" experiment (docs/ADAPTIVE.md; version
-- 10): grid_point indexes the points of the axes other than the plane (the sweep point of
-- lattice point (i, j) is grid_point x lattice_points^2 + i x lattice_points + j), values_json
-- their values by axis name. level is the trace's level being analysed (0 the coarse grid;
-- levels + 1 once done), evaluations the points analysed, stable_fraction the share of the
-- finest lattice the trace classifies stable (of what is traced so far), polylines_json the
-- boundary as [[[x, y], ...], ...] (closed ones repeat their first point; empty until done).
-- Rewritten as each level is stored; status 'tracing' until the last level is ('done').
CREATE TABLE IF NOT EXISTS boundaries (
  experiment_id   INTEGER NOT NULL REFERENCES experiments (id) ON DELETE CASCADE,
  grid_point      INTEGER NOT NULL CHECK (grid_point >= 0),
  values_json     TEXT    NOT NULL,
  status          TEXT    NOT NULL CHECK (status IN (@boundaries.status@)),
  level           INTEGER NOT NULL CHECK (level >= 0),
  evaluations     INTEGER NOT NULL CHECK (evaluations >= 0),
  lattice_points  INTEGER NOT NULL CHECK (lattice_points >= 2),
  stable_fraction REAL    NOT NULL CHECK (stable_fraction BETWEEN 0 AND 1),
  polylines_json  TEXT    NOT NULL,
  PRIMARY KEY (experiment_id, grid_point)
) WITHOUT ROWID;

-- Per-point sums over the stored trials, the part of the aggregates that needs no sqrt:
-- steady = the trials without skid; *_mean over them; *_ss the sum of squared deviations
-- from that mean (two passes, so no cancellation). [W]'s balance metric is summed over every
-- trial that has one (balance_metric_trials: the bikebot's, each up to its end, a skid
-- included, version 11): the model riders skid in every trial (docs/DELAYS.md 7.6a).
CREATE VIEW IF NOT EXISTS trial_point_sums AS
WITH means AS (
  SELECT experiment_id, point,
         COUNT(*)                                           AS trials,
         SUM(skid)                                          AS skids,
         SUM(skid = 0)                                      AS steady,
         AVG(CASE WHEN skid = 0 THEN rms_cog_lean END)      AS rms_cog_lean_mean,
         AVG(CASE WHEN skid = 0 THEN max_curvature END)     AS max_curvature_mean,
         AVG(CASE WHEN skid = 0 THEN max_steer_rate END)    AS max_steer_rate_mean,
         COUNT(balance_metric)                              AS balance_metric_trials,
         AVG(balance_metric)                                AS balance_metric_mean
  FROM trial_rows GROUP BY experiment_id, point
)
SELECT m.experiment_id, m.point, m.trials, m.skids, m.steady,
       m.rms_cog_lean_mean, m.max_curvature_mean, m.max_steer_rate_mean,
       m.balance_metric_trials, m.balance_metric_mean,
       (SELECT TOTAL((t.rms_cog_lean - m.rms_cog_lean_mean) * (t.rms_cog_lean - m.rms_cog_lean_mean))
          FROM trial_rows t WHERE t.experiment_id = m.experiment_id AND t.point = m.point
                          AND t.skid = 0) AS rms_cog_lean_ss,
       (SELECT TOTAL((t.max_curvature - m.max_curvature_mean) * (t.max_curvature - m.max_curvature_mean))
          FROM trial_rows t WHERE t.experiment_id = m.experiment_id AND t.point = m.point
                          AND t.skid = 0) AS max_curvature_ss,
       -- Only where there is one (the bikebot's points): no third pass over other points.
       CASE WHEN m.balance_metric_trials > 0 THEN
         (SELECT TOTAL((t.balance_metric - m.balance_metric_mean) * (t.balance_metric - m.balance_metric_mean))
            FROM trial_rows t WHERE t.experiment_id = m.experiment_id AND t.point = m.point
                            AND t.balance_metric IS NOT NULL) END AS balance_metric_ss
FROM means m;

-- The same sums over the summary blocks of a "store": "summary" experiment (version 12), by
-- Chan et al.'s rule for merging parts: n = sum n_b, mean = sum n_b mean_b / n,
-- ss = sum m2_b + sum n_b (mean_b - mean)^2 (no cancellation: each term is >= 0).
CREATE VIEW IF NOT EXISTS block_point_sums AS
WITH means AS (
  SELECT experiment_id, point,
         SUM(trials)                                                AS trials,
         SUM(skids)                                                 AS skids,
         SUM(trials - skids)                                        AS steady,
         SUM(rms_cog_lean_count * rms_cog_lean_mean) / SUM(rms_cog_lean_count)
                                                                    AS rms_cog_lean_mean,
         SUM(max_curvature_count * max_curvature_mean) / SUM(max_curvature_count)
                                                                    AS max_curvature_mean,
         SUM(max_steer_rate_count * max_steer_rate_mean) / SUM(max_steer_rate_count)
                                                                    AS max_steer_rate_mean,
         SUM(balance_metric_count)                                  AS balance_metric_trials,
         SUM(balance_metric_count * balance_metric_mean) / SUM(balance_metric_count)
                                                                    AS balance_metric_mean
  FROM trial_blocks GROUP BY experiment_id, point
)
SELECT m.experiment_id, m.point, m.trials, m.skids, m.steady,
       m.rms_cog_lean_mean, m.max_curvature_mean, m.max_steer_rate_mean,
       m.balance_metric_trials, m.balance_metric_mean,
       (SELECT TOTAL(b.rms_cog_lean_m2 + b.rms_cog_lean_count * (b.rms_cog_lean_mean - m.rms_cog_lean_mean) * (b.rms_cog_lean_mean - m.rms_cog_lean_mean))
          FROM trial_blocks b WHERE b.experiment_id = m.experiment_id AND b.point = m.point
                                AND b.rms_cog_lean_count > 0) AS rms_cog_lean_ss,
       (SELECT TOTAL(b.max_curvature_m2 + b.max_curvature_count * (b.max_curvature_mean - m.max_curvature_mean) * (b.max_curvature_mean - m.max_curvature_mean))
          FROM trial_blocks b WHERE b.experiment_id = m.experiment_id AND b.point = m.point
                                AND b.max_curvature_count > 0) AS max_curvature_ss,
       CASE WHEN m.balance_metric_trials > 0 THEN
       (SELECT TOTAL(b.balance_metric_m2 + b.balance_metric_count * (b.balance_metric_mean - m.balance_metric_mean) * (b.balance_metric_mean - m.balance_metric_mean))
          FROM trial_blocks b WHERE b.experiment_id = m.experiment_id AND b.point = m.point
                                AND b.balance_metric_count > 0) END AS balance_metric_ss
FROM means m;

-- Either form's sums: an experiment has rows in one of trials and trial_blocks only.
CREATE VIEW IF NOT EXISTS point_sums AS
SELECT * FROM trial_point_sums
UNION ALL
SELECT * FROM block_point_sums;

-- The per-point aggregates as [M] reports them, for every point of every experiment (points
-- without stored trials have trials = 0 and NULL aggregates):
--   skid_pct = 100 k / n with its Wilson score 95% interval (z = 1.959963984540054):
--     centre = (p + z^2 / (2n)) / (1 + z^2 / n),
--     half   = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / (4 n^2)),   in %;
--   over the trials without skid: mean and sample standard deviation (n - 1) of the RMS
--   combined-CoG lean angle and of the maximum curvature (NULL below 2 trials for the sd);
--   over every trial with a balance metric (the bikebot's, skids included), its count, mean
--   and sd (version 11; ResultStore::point_summaries adds its Student t 95% interval).
-- The interval's ends are clamped to [0, 100] %. These are the only computation of the
-- aggregates: ResultStore::point_summaries reads this view. Needs sqrt (SQLite's math
-- functions, 3.35+; ResultStore registers one where they are missing). Without sqrt,
-- point_sums has everything but the final roots.
CREATE VIEW IF NOT EXISTS point_summary AS
WITH z AS (SELECT 1.959963984540054 AS z),
s AS (
  -- Two arms rather than points LEFT JOIN point_sums, so that a query's experiment_id (and
  -- point) reaches the trials index instead of summing every experiment's trials first.
  SELECT ps.experiment_id, ps.point, p.values_json, p.model, ps.trials, ps.skids, ps.steady,
         CAST(ps.skids AS REAL) / ps.trials AS p_skid,
         ps.rms_cog_lean_mean, ps.rms_cog_lean_ss, ps.max_curvature_mean, ps.max_curvature_ss,
         ps.max_steer_rate_mean, ps.balance_metric_trials, ps.balance_metric_mean,
         ps.balance_metric_ss
  FROM point_sums ps JOIN points p ON p.experiment_id = ps.experiment_id AND p.point = ps.point
  UNION ALL
  SELECT p.experiment_id, p.point, p.values_json, p.model, 0, 0, 0, NULL, NULL, NULL, NULL, NULL, NULL,
         0, NULL, NULL
  FROM points p
  WHERE NOT EXISTS (SELECT 1 FROM trial_rows t WHERE t.experiment_id = p.experiment_id AND t.point = p.point)
    AND NOT EXISTS (SELECT 1 FROM trial_blocks b
                    WHERE b.experiment_id = p.experiment_id AND b.point = p.point)
)
SELECT s.experiment_id, s.point, s.values_json, s.model, s.trials, s.skids,
       100.0 * s.p_skid AS skid_pct,
       100.0 * MAX(0.0, (s.p_skid + z.z * z.z / (2.0 * s.trials)) / (1.0 + z.z * z.z / s.trials)
                        - z.z / (1.0 + z.z * z.z / s.trials)
                          * sqrt(s.p_skid * (1.0 - s.p_skid) / s.trials
                                 + z.z * z.z / (4.0 * s.trials * s.trials))) AS skid_ci_low,
       100.0 * MIN(1.0, (s.p_skid + z.z * z.z / (2.0 * s.trials)) / (1.0 + z.z * z.z / s.trials)
                        + z.z / (1.0 + z.z * z.z / s.trials)
                          * sqrt(s.p_skid * (1.0 - s.p_skid) / s.trials
                                 + z.z * z.z / (4.0 * s.trials * s.trials))) AS skid_ci_high,
       s.steady AS steady_trials,
       s.rms_cog_lean_mean,
       CASE WHEN s.steady >= 2 THEN sqrt(s.rms_cog_lean_ss / (s.steady - 1)) END AS rms_cog_lean_sd,
       s.max_curvature_mean,
       CASE WHEN s.steady >= 2 THEN sqrt(s.max_curvature_ss / (s.steady - 1)) END AS max_curvature_sd,
       s.max_steer_rate_mean,
       s.balance_metric_trials,
       s.balance_metric_mean,
       CASE WHEN s.balance_metric_trials >= 2
            THEN sqrt(s.balance_metric_ss / (s.balance_metric_trials - 1)) END AS balance_metric_sd
FROM s CROSS JOIN z;

-- Adjacent points along each swept axis, compared as `bikeofc compare POINT_A POINT_B` does
-- at 95% (cli/report/point_comparison.hpp; docs/PAIRED.md). Two points of a trials experiment are
-- adjacent along an axis when point_b is the next point after point_a (in expansion order)
-- that has the same values on every other axis: in a grid, the axis's next value. In a zip,
-- whose axes move together, every next point is adjacent, listed once per axis. With
-- "random_numbers": "common" the pairs are paired (trial k of a with trial k of b): the skid
-- interval is Newcombe's paired hybrid score interval (Wilson intervals of both proportions
-- and the phi correlation of the 2x2 table), with McNemar's exact p-value from the discordant
-- counts, and the measures' interval is the paired t interval over the pairs in which
-- neither skids. Otherwise the points are independent samples: Newcombe's unpaired interval
-- (the same formula with phi = 0) and Welch's t interval over each point's trials without
-- skid; paired, the McNemar and discordant columns are NULL otherwise. Differences are
-- point_a - point_b; skid ones as proportions. The t quantile is the Cornish-Fisher
-- expansion of Student's t to 1/df^4 (Abramowitz and Stegun 26.7.5): relative error below
-- 1.2e-7 for df >= 20, where the interval columns are given, NULL below (there,
-- `bikeofc compare` computes the exact quantile). Computed over every experiment: filter
-- the result by experiment_id. Needs SQLite's math functions sqrt, ln, exp and power
-- (ResultStore registers its own where they are missing).
CREATE VIEW IF NOT EXISTS adjacent_comparison AS
WITH RECURSIVE
axes AS (
  SELECT e.id AS experiment_id, a.value AS axis,
         COALESCE(json_extract(e.spec_json, '$.combine'), 'grid') = 'zip' AS zipped,
         COALESCE(json_extract(e.spec_json, '$.random_numbers'), 'independent') = 'common'
           AS paired
  FROM experiments e, json_each(e.axes_json) a
  WHERE e.kind = 'trials'
),
neighbours AS (
  SELECT * FROM (
    SELECT x.experiment_id, x.axis, x.paired, p.point AS point_a,
           LEAD(p.point) OVER w AS point_b,
           json_extract(p.values_json, '$."' || x.axis || '"') AS value_a,
           LEAD(json_extract(p.values_json, '$."' || x.axis || '"')) OVER w AS value_b
    FROM axes x JOIN points p ON p.experiment_id = x.experiment_id
    WINDOW w AS (PARTITION BY x.experiment_id, x.axis,
                              CASE WHEN x.zipped THEN ''
                                   ELSE json_remove(p.values_json, '$."' || x.axis || '"') END
                 ORDER BY p.point))
  WHERE point_b IS NOT NULL
),
matched AS MATERIALIZED (
  SELECT n.experiment_id, n.axis, n.point_a, ta.skid AS skid_a, tb.skid AS skid_b,
         ta.rms_cog_lean - tb.rms_cog_lean AS lean_d,
         ta.max_curvature - tb.max_curvature AS curvature_d
  FROM neighbours n
  JOIN trial_rows ta ON ta.experiment_id = n.experiment_id AND ta.point = n.point_a
  JOIN trial_rows tb ON tb.experiment_id = n.experiment_id AND tb.point = n.point_b
                AND tb.trial = ta.trial
  WHERE n.paired
),
paired_means AS (
  SELECT experiment_id, axis, point_a, COUNT(*) AS pairs,
         SUM(skid_a AND skid_b) AS both_skid, SUM(skid_a AND NOT skid_b) AS a_only,
         SUM(skid_b AND NOT skid_a) AS b_only, SUM(NOT skid_a AND NOT skid_b) AS steady,
         AVG(CASE WHEN NOT skid_a AND NOT skid_b THEN lean_d END) AS lean_mean,
         AVG(CASE WHEN NOT skid_a AND NOT skid_b THEN curvature_d END) AS curvature_mean
  FROM matched GROUP BY experiment_id, axis, point_a
),
-- Sums of squared deviations from the mean (two passes, so no cancellation).
paired_stats AS (
  SELECT m.*,
         TOTAL((x.lean_d - m.lean_mean) * (x.lean_d - m.lean_mean))
           FILTER (WHERE NOT x.skid_a AND NOT x.skid_b) AS lean_ss,
         TOTAL((x.curvature_d - m.curvature_mean) * (x.curvature_d - m.curvature_mean))
           FILTER (WHERE NOT x.skid_a AND NOT x.skid_b) AS curvature_ss
  FROM paired_means m
  JOIN matched x ON x.experiment_id = m.experiment_id AND x.axis = m.axis
                AND x.point_a = m.point_a
  GROUP BY m.experiment_id, m.axis, m.point_a
),
-- McNemar: P(X <= min(b, c)) for X ~ Binomial(b + c, 1/2), summed in log space (2^-n
-- underflows for n > 1074 while the larger terms do not).
mcnemar (experiment_id, axis, point_a, k, m, n, log_term, cdf) AS (
  SELECT experiment_id, axis, point_a, 0, MIN(a_only, b_only), a_only + b_only,
         -(a_only + b_only) * ln(2.0), exp(-(a_only + b_only) * ln(2.0))
  FROM paired_means WHERE a_only + b_only > 0
  UNION ALL
  SELECT experiment_id, axis, point_a, k + 1, m, n, log_term + ln((n - k) * 1.0 / (k + 1)),
         cdf + exp(log_term + ln((n - k) * 1.0 / (k + 1)))
  FROM mcnemar WHERE k < m
),
-- Both kinds of pair in one shape: counts, phi, and each measure's difference, the variance
-- of that difference (se^2) and its degrees of freedom.
stats AS (
  SELECT n.experiment_id, n.axis, n.point_a, n.point_b, n.value_a, n.value_b, 1 AS paired,
         s.pairs AS trials_a, s.pairs AS trials_b, s.both_skid + s.a_only AS skids_a,
         s.both_skid + s.b_only AS skids_b, s.a_only, s.b_only,
         CASE WHEN (s.both_skid + s.a_only) * (s.b_only + s.steady) * (s.both_skid + s.b_only)
                   * (s.a_only + s.steady) = 0 THEN 0.0
              ELSE (1.0 * s.both_skid * s.steady - 1.0 * s.a_only * s.b_only)
                   / sqrt(1.0 * (s.both_skid + s.a_only) * (s.b_only + s.steady)
                          * (s.both_skid + s.b_only) * (s.a_only + s.steady)) END AS phi,
         s.steady,
         s.lean_mean AS lean_d, s.lean_ss / (s.steady - 1) / s.steady AS lean_v,
         s.steady - 1 AS lean_df,
         s.curvature_mean AS curvature_d, s.curvature_ss / (s.steady - 1) / s.steady
           AS curvature_v, s.steady - 1 AS curvature_df,
         CASE WHEN s.a_only + s.b_only = 0 THEN 1.0
              ELSE MIN(1.0, 2.0 * (SELECT c.cdf FROM mcnemar c
                                   WHERE c.experiment_id = s.experiment_id AND c.axis = s.axis
                                     AND c.point_a = s.point_a AND c.k = c.m)) END
           AS mcnemar_exact_p
  FROM neighbours n
  JOIN paired_stats s ON s.experiment_id = n.experiment_id AND s.axis = n.axis
                     AND s.point_a = n.point_a
  WHERE n.paired
  UNION ALL
  SELECT n.experiment_id, n.axis, n.point_a, n.point_b, n.value_a, n.value_b, 0,
         a.trials, b.trials, a.skids, b.skids, NULL, NULL, 0.0, MIN(a.steady, b.steady),
         a.rms_cog_lean_mean - b.rms_cog_lean_mean,
         a.rms_cog_lean_ss / (a.steady - 1) / a.steady
           + b.rms_cog_lean_ss / (b.steady - 1) / b.steady, NULL,
         a.max_curvature_mean - b.max_curvature_mean,
         a.max_curvature_ss / (a.steady - 1) / a.steady
           + b.max_curvature_ss / (b.steady - 1) / b.steady, NULL, NULL
  FROM neighbours n
  JOIN point_sums a ON a.experiment_id = n.experiment_id AND a.point = n.point_a
  JOIN point_sums b ON b.experiment_id = n.experiment_id AND b.point = n.point_b
  WHERE NOT n.paired
),
-- Welch-Satterthwaite degrees of freedom for the independent pairs.
welch AS (
  SELECT s.*,
         COALESCE(s.lean_df, CASE WHEN s.lean_v = 0 THEN a.steady + b.steady - 2.0 ELSE
           s.lean_v * s.lean_v
           / (POWER(a.rms_cog_lean_ss / (a.steady - 1) / a.steady, 2) / (a.steady - 1)
              + POWER(b.rms_cog_lean_ss / (b.steady - 1) / b.steady, 2) / (b.steady - 1)) END)
           AS lean_dof,
         COALESCE(s.curvature_df, CASE WHEN s.curvature_v = 0 THEN a.steady + b.steady - 2.0 ELSE
           s.curvature_v * s.curvature_v
           / (POWER(a.max_curvature_ss / (a.steady - 1) / a.steady, 2) / (a.steady - 1)
              + POWER(b.max_curvature_ss / (b.steady - 1) / b.steady, 2) / (b.steady - 1)) END)
           AS curvature_dof
  FROM stats s
  LEFT JOIN point_sums a ON NOT s.paired AND a.experiment_id = s.experiment_id
                        AND a.point = s.point_a
  LEFT JOIN point_sums b ON NOT s.paired AND b.experiment_id = s.experiment_id
                        AND b.point = s.point_b
),
z AS (SELECT 1.959963984540054 AS z),
-- Each side's Wilson score interval (as point_summary), and the t quantiles:
-- t = z + g1/df + g2/df^2 + g3/df^3 + g4/df^4 with g1 = (z^3 + z)/4,
-- g2 = (5z^5 + 16z^3 + 3z)/96, g3 = (3z^7 + 19z^5 + 17z^3 - 15z)/384,
-- g4 = (79z^9 + 776z^7 + 1482z^5 - 1920z^3 - 945z)/92160 at z above.
w AS (
  SELECT v.*, CAST(v.skids_a AS REAL) / v.trials_a AS p_a, CAST(v.skids_b AS REAL) / v.trials_b AS p_b,
         MAX(0.0, (v.skids_a + z.z * z.z / 2) / (v.trials_a + z.z * z.z)
                  - z.z * sqrt(v.skids_a * (v.trials_a - v.skids_a) * 1.0 / v.trials_a
                               + z.z * z.z / 4) / (v.trials_a + z.z * z.z)) AS low_a,
         MIN(1.0, (v.skids_a + z.z * z.z / 2) / (v.trials_a + z.z * z.z)
                  + z.z * sqrt(v.skids_a * (v.trials_a - v.skids_a) * 1.0 / v.trials_a
                               + z.z * z.z / 4) / (v.trials_a + z.z * z.z)) AS high_a,
         MAX(0.0, (v.skids_b + z.z * z.z / 2) / (v.trials_b + z.z * z.z)
                  - z.z * sqrt(v.skids_b * (v.trials_b - v.skids_b) * 1.0 / v.trials_b
                               + z.z * z.z / 4) / (v.trials_b + z.z * z.z)) AS low_b,
         MIN(1.0, (v.skids_b + z.z * z.z / 2) / (v.trials_b + z.z * z.z)
                  + z.z * sqrt(v.skids_b * (v.trials_b - v.skids_b) * 1.0 / v.trials_b
                               + z.z * z.z / 4) / (v.trials_b + z.z * z.z)) AS high_b,
         CASE WHEN v.lean_dof >= 20 THEN z.z + 2.372271230298562 / v.lean_dof
              + 2.8224986157396112 / POWER(v.lean_dof, 2) + 2.555849679507722 / POWER(v.lean_dof, 3)
              + 1.5895340533938225 / POWER(v.lean_dof, 4) END AS lean_t,
         CASE WHEN v.curvature_dof >= 20 THEN z.z + 2.372271230298562 / v.curvature_dof
              + 2.8224986157396112 / POWER(v.curvature_dof, 2)
              + 2.555849679507722 / POWER(v.curvature_dof, 3)
              + 1.5895340533938225 / POWER(v.curvature_dof, 4) END AS curvature_t
  FROM welch v CROSS JOIN z
)
SELECT experiment_id, axis, point_a, point_b, value_a, value_b, paired,
       trials_a, trials_b, skids_a, skids_b,
       p_a - p_b AS skid_difference,
       MAX(-1.0, p_a - p_b - sqrt(MAX(0.0, (p_a - low_a) * (p_a - low_a)
                                           - 2.0 * phi * (p_a - low_a) * (high_b - p_b)
                                           + (high_b - p_b) * (high_b - p_b))))
         AS skid_difference_low,
       MIN(1.0, p_a - p_b + sqrt(MAX(0.0, (high_a - p_a) * (high_a - p_a)
                                          - 2.0 * phi * (high_a - p_a) * (p_b - low_b)
                                          + (p_b - low_b) * (p_b - low_b))))
         AS skid_difference_high,
       a_only AS discordant_a_only, b_only AS discordant_b_only, mcnemar_exact_p,
       steady AS steady_count,
       lean_d AS rms_cog_lean_difference,
       lean_d - lean_t * sqrt(lean_v) AS rms_cog_lean_difference_low,
       lean_d + lean_t * sqrt(lean_v) AS rms_cog_lean_difference_high,
       lean_dof AS rms_cog_lean_df,
       curvature_d AS max_curvature_difference,
       curvature_d - curvature_t * sqrt(curvature_v) AS max_curvature_difference_low,
       curvature_d + curvature_t * sqrt(curvature_v) AS max_curvature_difference_high,
       curvature_dof AS max_curvature_df
FROM w;

-- Progress per experiment, in results of its kind (trials, or points analysed).
CREATE VIEW IF NOT EXISTS experiment_progress AS
SELECT e.id, e.name, e.status, e.status_message, e.kind, e.results_total, e.results_done,
       COALESCE((SELECT SUM(f.count) FROM failed_jobs f WHERE f.experiment_id = e.id), 0)
         AS results_failed,
       e.created_at, e.updated_at, e.core_version
FROM experiments e;

-- The schema's identity (as Chromium's sql::MetaTable): user_version is the version this
-- file's DDL makes, compatible_version the oldest schema version whose builds can still read
-- and write a database of this version. Version 6 only added this table and rewrote
-- point_summary (the same columns), so a version-5 reader would read it as it is; version 7
-- renamed the experiments' counts (trials_total, trials_done) to results_total and
-- results_done, which no older build reads. Version 8 lets points.model be 'bikebot' and
-- adds the adjacent_comparison view; a version-7 build reads and writes it as it is (it
-- writes no bikebot point and does not read the view). Version 9 adds the kind 'threshold'
-- and the thresholds table; an older build cannot read a threshold experiment's row. Version
-- 10 adds the kind 'boundary' and the boundaries table; a version-9 build cannot read a
-- boundary experiment's row. Version 11 adds trials.balance_metric and its aggregates to
-- point_sums and point_summary; a version-10 build could read it, but the bikebot trials it
-- stored would lack their balance metric, and a point's BM would then average a subset of its
-- trials without a word, so no older build writes it. Version 12 adds the trial_blocks table
-- of "store": "summary" experiments and point_sums over either form; a version-11 build would
-- count such an experiment's points as empty and, resuming it, store trial rows beside its
-- blocks, so no older build reads it. Version 13 moves the trials' provenance (worker, core
-- version, build flags, stored_at) into the provenance table and the rows into trial_rows,
-- `trials` becoming a view of the same columns; a version-12 build would insert into the
-- view, so no older build writes it.
CREATE TABLE IF NOT EXISTS schema_meta (
  key   TEXT PRIMARY KEY,
  value INTEGER NOT NULL
) WITHOUT ROWID;
INSERT INTO schema_meta (key, value) VALUES ('compatible_version', 13)
  ON CONFLICT (key) DO UPDATE SET value = excluded.value;
PRAGMA user_version = 13;
