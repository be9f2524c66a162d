// The SQLite result database (result_store.hpp, schemas/results.sql): a facade over one
// connection, whose tables are classes of their own (experiment_table.hpp, point_table.hpp,
// point_summary_view.hpp, failed_job_table.hpp, resume_attempt_table.hpp, and each kind's in
// kinds/<kind>/storage/: trial_row_table.hpp, trial_block_table.hpp, stability_table.hpp,
// threshold_table.hpp, boundary_table.hpp),
// as Chromium's history database is built from per-table classes. The facade checks that
// the store is writable, holds the transactions of the writes that are not a storing path's
// batch, and names what was not stored when the disk refuses it.

#include "bikeofc/storage/result_store.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "bikeofc/kinds/storage_kinds.hpp"
#include "bikeofc/storage/database_lock.hpp"
#include "experiment_table.hpp"
#include "failed_job_table.hpp"
#include "point_summary_view.hpp"
#include "point_table.hpp"
#include "result_file.hpp"
#include "resume_attempt_table.hpp"
#include "sqlite_connection.hpp"
#include "store_support.hpp"

namespace bikeofc::storage {

using detail::Connection;
using detail::saying_what_failed;
using detail::Transaction;
using detail::utc_now;

struct ResultStore::Impl {
  Connection connection;
  bool read_only;
  std::int64_t schema_version;
  detail::ExperimentTable experiments{connection, schema_version};
  detail::PointTable points{connection};
  detail::TrialRowTable trial_rows{connection, schema_version};
  detail::TrialBlockTable trial_blocks{connection, schema_version};
  detail::StabilityTable stability{connection};
  detail::PointSummaryView point_summaries{connection, schema_version};
  detail::FailedJobTable failed_jobs{connection};
  detail::ResumeAttemptTable resume_attempts{connection};
  detail::ThresholdTable thresholds{connection};
  detail::BoundaryTable boundaries{connection};

  Impl(const std::string& path, OpenMode mode)
      : connection(checked_path(path, mode), mode == OpenMode::read_only),
        read_only(mode == OpenMode::read_only),
        schema_version(detail::prepare_result_file(connection, path, read_only)) {}

  static const std::string& checked_path(const std::string& path, OpenMode mode) {
    if (mode == OpenMode::read_only && !std::filesystem::exists(path)) {
      throw std::runtime_error("result database '" + path + "' does not exist");
    }
    return path;
  }

  void require_writable(const char* what) const {
    if (read_only) {
      throw std::logic_error(std::string(what) + " on a result database opened read-only");
    }
  }

  // Runs `body` in one transaction; `what` names what was not stored if the disk refuses it.
  template <class Body>
  void write(const std::string& what, Body body) {
    saying_what_failed(what, [&] {
      Transaction transaction(connection);
      body();
      transaction.commit();
    });
  }

  // Deletes an experiment that is accepting, with its points, kPointsPerTransaction at a time.
  void delete_accepting_experiment(std::int64_t experiment_id) {
    const std::int64_t last_point = points.last_point(experiment_id).value_or(-1);
    for (std::int64_t begin = 0; begin <= last_point; begin += kPointsPerTransaction) {
      Transaction transaction(connection);
      points.remove(experiment_id, begin, begin + kPointsPerTransaction);
      transaction.commit();
    }
    experiments.delete_accepting(experiment_id);
  }
};

ResultStore::ResultStore(const std::string& path) : ResultStore(path, OpenMode::read_write) {}

ResultStore::ResultStore(const std::string& path, OpenMode mode)
    : impl_(std::make_unique<Impl>(path, mode)) {}

ResultStore::~ResultStore() = default;

std::int64_t ResultStore::create_experiment(const spec::ExperimentSpec& experiment,
                                            std::string_view core_version,
                                            const PointProgress& progress) {
  impl_->require_writable("create_experiment");
  Connection& db = impl_->connection;
  const std::string now = utc_now();
  const std::int64_t id =
      saying_what_failed("cannot store experiment \"" + experiment.name + "\"", [&] {
        Transaction transaction(db);
        const std::int64_t new_id =
            impl_->experiments.insert_accepting(experiment, core_version, now);
        transaction.commit();
        return new_id;
      });
  try {
    saying_what_failed("cannot store the points of experiment " + std::to_string(id), [&] {
      const std::int64_t total = experiment.point_count();
      for (std::int64_t begin = 0; begin < total; begin += kPointsPerTransaction) {
        const std::int64_t end = std::min(total, begin + kPointsPerTransaction);
        Transaction transaction(db);
        for (std::int64_t index = begin; index < end; ++index) {
          impl_->points.insert(id, experiment.point(index));
        }
        transaction.commit();
        if (progress && !progress(end, total)) {
          throw ExperimentCreationStopped("creating experiment \"" + experiment.name +
                                          "\" was stopped after " + std::to_string(end) + " of " +
                                          std::to_string(total) + " points");
        }
      }
      // Acknowledged from here on.
      impl_->experiments.mark_queued(id);
    });
  } catch (...) {
    try {
      impl_->delete_accepting_experiment(id);
    } catch (const std::exception&) {
      // Left accepting (e.g. the disk is still full): never resumed; discard_accepting()
      // removes it at the next start.
    }
    throw;
  }
  return id;
}

std::int64_t ResultStore::discard_accepting() {
  impl_->require_writable("discard_accepting");
  const std::vector<std::int64_t> ids = impl_->experiments.accepting_ids();
  saying_what_failed("cannot discard experiments left accepting", [&] {
    for (const std::int64_t id : ids) impl_->delete_accepting_experiment(id);
  });
  return static_cast<std::int64_t>(ids.size());
}

std::int64_t ResultStore::insert_trials(std::span<const StoredTrial> trials) {
  impl_->require_writable("insert_trials");
  return impl_->trial_rows.insert(trials);
}

std::int64_t ResultStore::insert_stability(std::span<const StoredStability> rows) {
  impl_->require_writable("insert_stability");
  return impl_->stability.insert(rows);
}

std::int64_t ResultStore::insert_trial_blocks(std::span<const StoredTrialBlock> rows) {
  impl_->require_writable("insert_trial_blocks");
  return impl_->trial_blocks.insert(rows);
}

std::vector<StoredTrialBlock> ResultStore::trial_blocks(std::int64_t experiment_id,
                                                        std::optional<std::int64_t> point) {
  return impl_->trial_blocks.read(experiment_id, point);
}

std::vector<PointStabilityRow> ResultStore::point_stabilities(std::int64_t experiment_id) {
  return impl_->stability.points(experiment_id);
}

std::vector<std::pair<std::int64_t, core::PointStability>> ResultStore::stored_analyses(
    std::int64_t experiment_id) {
  return impl_->stability.analyses(experiment_id);
}

void ResultStore::record_failed_job(std::int64_t experiment_id, std::int64_t point,
                                    std::int64_t first_trial, std::int64_t count,
                                    std::string_view error) {
  impl_->require_writable("record_failed_job");
  const std::string now = utc_now();
  impl_->write("cannot record a failed job of experiment " + std::to_string(experiment_id), [&] {
    impl_->failed_jobs.insert(experiment_id, {point, first_trial, count, std::string(error), now});
    impl_->experiments.touch(experiment_id, now);
  });
}

std::int64_t ResultStore::count_resume_attempt(std::int64_t experiment_id) {
  impl_->require_writable("count_resume_attempt");
  std::int64_t attempts = 0;
  impl_->write("cannot count a resumption of experiment " + std::to_string(experiment_id),
               [&] { attempts = impl_->resume_attempts.count(experiment_id, utc_now()); });
  return attempts;
}

void ResultStore::clear_resume_attempts(std::int64_t experiment_id) {
  impl_->require_writable("clear_resume_attempts");
  saying_what_failed("cannot clear the resumptions of experiment " + std::to_string(experiment_id),
                     [&] { impl_->resume_attempts.clear(experiment_id); });
}

void ResultStore::set_status(std::int64_t experiment_id, ExperimentStatus status,
                             std::string_view message) {
  impl_->require_writable("set_status");
  if (status == ExperimentStatus::interrupted) {
    throw std::logic_error("set_status: \"interrupted\" is never stored (reported_status)");
  }
  bool found = false;
  impl_->write(
      "cannot set experiment " + std::to_string(experiment_id) + " " +
          std::string(to_string(status)),
      [&] { found = impl_->experiments.update_status(experiment_id, status, message, utc_now()); });
  if (!found) throw std::runtime_error("no experiment " + std::to_string(experiment_id));
}

std::vector<ExperimentRow> ResultStore::experiments() { return impl_->experiments.all(); }

std::optional<ExperimentRow> ResultStore::experiment(std::int64_t id) {
  return impl_->experiments.find(id);
}

std::vector<ExperimentRow> ResultStore::reported_experiments() {
  std::vector<ExperimentRow> rows = experiments();
  const bool open = coordinator_open();
  for (ExperimentRow& row : rows) row.status = reported_status(row.status, row.results_done, open);
  return rows;
}

std::optional<ExperimentRow> ResultStore::reported_experiment(std::int64_t id) {
  std::optional<ExperimentRow> row = experiment(id);
  if (row) row->status = reported_status(row->status, row->results_done, coordinator_open());
  return row;
}

bool ResultStore::coordinator_open() {
  const std::string& path = impl_->connection.path();
  if (path.empty() || path == ":memory:") return true;  // nothing to ask: as stored
  return DatabaseLock::held(path).value_or(true);       // unknown: as stored
}

std::optional<ExperimentRow> ResultStore::latest_experiment_with_hash(
    std::string_view spec_hash, std::string_view core_version) {
  return impl_->experiments.latest_with_hash(spec_hash, core_version);
}

ResultStore::SameSpec ResultStore::same_spec(std::string_view spec_hash,
                                             std::string_view core_version) {
  SameSpec same;
  if (auto latest = latest_experiment_with_hash(spec_hash, core_version);
      latest && latest->status == ExperimentStatus::done) {
    same.done = std::move(latest);
    return same;
  }
  same.unfinished = unfinished_experiment_with_hash(spec_hash, core_version);
  return same;
}

std::optional<ExperimentRow> ResultStore::unfinished_experiment_with_hash(
    std::string_view spec_hash, std::string_view core_version) {
  return impl_->experiments.unfinished_with_hash(spec_hash, core_version);
}

std::vector<FailedJob> ResultStore::failed_jobs(std::int64_t experiment_id) {
  return impl_->failed_jobs.missing(experiment_id);
}

std::vector<std::pair<std::int64_t, std::int64_t>> ResultStore::stored_trial_keys(
    std::int64_t experiment_id) {
  return stored_trial_keys(experiment_id, 0, std::numeric_limits<std::int64_t>::max());
}

std::vector<std::pair<std::int64_t, std::int64_t>> ResultStore::stored_trial_keys(
    std::int64_t experiment_id, std::int64_t point_begin, std::int64_t point_end) {
  auto keys = impl_->trial_rows.keys(experiment_id, point_begin, point_end);
  if (!keys.empty()) return keys;
  // A summary experiment (it has rows in one table only): its blocks' trials.
  return impl_->trial_blocks.trial_keys(experiment_id, point_begin, point_end);
}

std::vector<std::int64_t> ResultStore::analysed_points(std::int64_t experiment_id,
                                                       std::int64_t point_begin,
                                                       std::int64_t point_end) {
  return impl_->stability.analysed_points(experiment_id, point_begin, point_end);
}

std::vector<PointSummary> ResultStore::point_summaries(std::int64_t experiment_id) {
  return impl_->point_summaries.read(experiment_id);
}

std::vector<StoredTrial> ResultStore::trials(std::int64_t experiment_id,
                                             std::optional<std::int64_t> point) {
  return impl_->trial_rows.read(experiment_id, point);
}

std::vector<TrialOutcomeKey> ResultStore::trial_outcomes(std::int64_t experiment_id) {
  return impl_->trial_rows.outcomes(experiment_id);
}

std::vector<TrialOutcomeKey> ResultStore::trial_outcomes_after(std::int64_t experiment_id,
                                                               std::int64_t* after) {
  return impl_->trial_rows.outcomes_after(experiment_id, after);
}

void ResultStore::store_thresholds(std::span<const StoredThreshold> rows) {
  impl_->require_writable("store_thresholds");
  if (rows.empty()) return;
  impl_->write(
      "cannot store the thresholds of experiment " + std::to_string(rows.front().experiment_id),
      [&] { impl_->thresholds.store(rows); });
}

std::vector<StoredThreshold> ResultStore::thresholds(std::int64_t experiment_id) {
  return impl_->thresholds.read(experiment_id);
}

void ResultStore::store_boundaries(std::span<const StoredBoundary> rows) {
  impl_->require_writable("store_boundaries");
  if (rows.empty()) return;
  impl_->write(
      "cannot store the boundaries of experiment " + std::to_string(rows.front().experiment_id),
      [&] { impl_->boundaries.store(rows); });
}

std::vector<StoredBoundary> ResultStore::boundaries(std::int64_t experiment_id) {
  return impl_->boundaries.read(experiment_id);
}

}  // namespace bikeofc::storage
