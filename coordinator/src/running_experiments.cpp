#include "running_experiments.hpp"

#include <limits>
#include <stdexcept>

#include "bikeofc/storage/experiment_progress.hpp"
#include "bikeofc/storage/storage_unavailable.hpp"
#include "coordinator_log.hpp"
#include "seconds_since.hpp"

namespace bikeofc::coordinator {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using storage::ExperimentStatus;

RunningExperiments::RunningExperiments(const CoordinatorOptions& options, std::string core_version,
                                       storage::ResultStore& store, ResultBuffer& buffer,
                                       JobScheduler& scheduler)
    : options_(options),
      core_version_(std::move(core_version)),
      store_(store),
      buffer_(buffer),
      scheduler_(scheduler),
      planner_(options.database_path, options.testing_crash_planning) {}

const std::string* RunningExperiments::why_not_resumable(std::int64_t id) const {
  auto it = not_resumable_.find(id);
  return it == not_resumable_.end() ? nullptr : &it->second;
}

void RunningExperiments::mark_started(Experiment& experiment) {
  if (experiment.started) return;
  experiment.started = true;
  try {
    store_.set_status(experiment.id, ExperimentStatus::running);
  } catch (const std::exception& error) {
    log(std::string("cannot mark the experiment running: ") + error.what());
  }
}

void RunningExperiments::stopped_cleanly() {
  for (auto& [id, experiment] : experiments_) resumed(*experiment);
}

void RunningExperiments::resume_unfinished() {
  // An experiment left half accepted by a crash was never acknowledged: it goes. On a full
  // disk it cannot (a delete writes too): it stays, never resumed, until a later start,
  // and the coordinator serves on, saying why nothing can be stored.
  try {
    if (const std::int64_t discarded = store_.discard_accepting(); discarded > 0) {
      log("discarded " + std::to_string(discarded) +
          " experiment(s) whose acceptance was interrupted");
    }
  } catch (const storage::StorageUnavailable& error) {
    log(std::string("starting without space to write: ") + error.what() +
        "; experiments left accepting are discarded at a later start, results cannot be "
        "stored until there is room (`bikeofc resume` continues what fails meanwhile)");
  }
  for (const storage::ExperimentRow& row : store_.experiments()) {
    if (row.status != ExperimentStatus::queued && row.status != ExperimentStatus::running) continue;
    if (row.core_version == core_version_ && breaks_crash_loop(row)) continue;
    try {
      start_experiment(row);
    } catch (const spec::SpecInvalid& error) {
      const std::string why = std::string("not resumed: ") + error.what();
      log("experiment " + std::to_string(row.id) + " " + why);
      try {
        store_.set_status(row.id, ExperimentStatus::failed, why);
      } catch (const std::exception&) {  // the disk is full, say: status says why
        not_resumable_[row.id] = why;
      }
    } catch (const std::exception& error) {
      log("cannot resume experiment " + std::to_string(row.id) + ": " + error.what());
    }
  }
}

/// The crash-loop breaker: an adaptive experiment whose resumption has ended the coordinator
/// (out of memory, say) max_resume_crashes starts in a row is marked failed, saying so,
/// instead of being resumed again, so that the deployment's other experiments run.
/// `bikeofc resume` tries it once more. True if it was marked failed.
bool RunningExperiments::breaks_crash_loop(const storage::ExperimentRow& row) {
  // A sweep's jobs are planned a few points at a time (JobCursor): nothing to break.
  if (!is_adaptive(row.computation)) return false;
  std::int64_t attempts = 0;
  try {
    attempts = store_.count_resume_attempt(row.id);
  } catch (const std::exception& error) {
    log(std::string("cannot count the resumption (resuming anyway): ") + error.what());
    return false;
  }
  const std::int64_t crashes = attempts - 1;  // the starts before this one that resumed it
  if (crashes < options_.max_resume_crashes) return false;
  const std::string why = "resuming it ended the coordinator " + std::to_string(crashes) +
                          " times in a row (out of memory, or killed, before its first round "
                          "was planned or its first results stored); not resumed again: "
                          "`bikeofc resume " +
                          std::to_string(row.id) + "` tries once more";
  log("experiment " + std::to_string(row.id) + " (" + row.name + ") failed: " + why);
  try {
    store_.set_status(row.id, ExperimentStatus::failed, why);
  } catch (const std::exception&) {
    not_resumable_[row.id] = why;
  }
  return true;
}

/// Its resumption got through: the breaker's count starts again.
void RunningExperiments::resumed(Experiment& experiment) {
  if (!experiment.resuming) return;
  try {
    store_.clear_resume_attempts(experiment.id);
    experiment.resuming = false;
  } catch (const std::exception&) {
    // Left for the next chance (a full disk refuses this too).
  }
}

/// Starts (or restarts) a stored experiment from its spec and its stored results.
/// @throws std::invalid_argument if it cannot run here (another core version).
void RunningExperiments::start_experiment(const storage::ExperimentRow& row) {
  if (row.core_version != core_version_) {
    const std::string why =
        "experiment " + std::to_string(row.id) + " was started by core " + row.core_version +
        " and this coordinator and its workers run core " + core_version_ +
        "; resume it with a build of that core (its results never mix versions)";
    not_resumable_[row.id] = why;
    throw std::invalid_argument(why);
  }
  // A stored spec was accepted once; do not refuse it now for its size. What planning it
  // costs is checked again: a spec an older build accepted must not take this coordinator
  // down at every start.
  spec::SpecLimits generous;
  generous.max_results_per_experiment = std::numeric_limits<std::int64_t>::max();
  generous.max_points = std::numeric_limits<std::int64_t>::max();
  generous.max_planning_bytes = options_.limits.max_planning_bytes;
  generous.max_planning_evaluations = options_.limits.max_planning_evaluations;
  spec::ExperimentSpec experiment = spec::parse_experiment(json::parse(row.spec_json), generous);
  log("resuming experiment " + std::to_string(row.id) + " (" + row.name + "): " +
      std::to_string(row.results_done) + " of " + std::to_string(experiment.results_total()) + " " +
      spec::results_noun(experiment.computation) + " stored, " +
      std::to_string(experiment.results_total() - row.results_done) + " to run");
  const bool adaptive = is_adaptive(experiment);
  add_experiment(row.id, std::move(experiment), row.results_done);
  experiments_[row.id]->resuming = adaptive;
}

void RunningExperiments::add_experiment(std::int64_t id, spec::ExperimentSpec spec,
                                        std::int64_t results_stored) {
  auto experiment = std::make_unique<Experiment>();
  experiment->id = id;
  experiment->results_total = spec.results_total();
  experiment->results_stored = results_stored;
  // A trial's estimate serves an analysis too (of the same loop; only deadlines use it).
  experiment->estimated_result_seconds = estimated_trial_seconds(spec);
  // An adaptive experiment's rounds are built, and rebuilt from the stored results, by the
  // RoundPlanner at its first refill_queue.
  if (!is_adaptive(spec)) {
    experiment->cursor = std::make_unique<JobCursor>(
        id, spec,
        JobCursor::Stored{[this, id](std::int64_t begin, std::int64_t end) {
                            return store_.stored_trial_keys(id, begin, end);
                          },
                          [this, id](std::int64_t begin, std::int64_t end) {
                            return store_.analysed_points(id, begin, end);
                          }});
  }
  experiment->spec = std::move(spec);
  not_resumable_.erase(id);
  experiments_[id] = std::move(experiment);
}

/// Keeps enough jobs queued for every slot and a margin, planning them lazily: first each
/// experiment with jobs to plan up to an equal share of that (so that the scheduler's fair
/// share has every experiment's jobs to choose from, however large the oldest), then the
/// rest oldest experiment first.
void RunningExperiments::refill_queue(std::size_t slots) {
  const std::size_t target = 2 * slots + 64;
  std::size_t planning = 0;
  for (const auto& [id, experiment] : experiments_)
    planning += experiment->failure || experiment->planned() ? 0 : 1;
  if (planning == 0) return;
  const std::size_t share = (target + planning - 1) / planning;
  for (const bool shared : {true, false}) {
    for (auto& [id, experiment] : experiments_) {
      // The shares may pass the target (by the jobs the oldest queued before): each
      // experiment gets its share all the same.
      if (!shared && scheduler_.queued() >= target) return;
      if (experiment->failure || experiment->planned()) continue;
      if (!experiment->cursor) {
        plan_rounds(*experiment);
        continue;
      }
      const std::size_t queued = static_cast<std::size_t>(scheduler_.queued_jobs(id));
      const std::size_t room =
          shared ? (queued < share ? share - queued : 0) : target - scheduler_.queued();
      if (room > 0)
        scheduler_.enqueue(experiment->cursor->next(room), experiment->estimated_result_seconds);
    }
  }
}

/// An adaptive experiment's next rounds, once every job of its current ones is stored: the
/// rounds are planned from the database alone (AdaptiveRounds), so a restarted coordinator
/// continues as this one would have, re-publishing the jobs of an incomplete round. The
/// planning runs on the RoundPlanner's thread; take_planned() collects it.
void RunningExperiments::plan_rounds(Experiment& experiment) {
  if (experiment.planning) return;
  if (scheduler_.queued_jobs(experiment.id) > 0 || scheduler_.outstanding_jobs(experiment.id) > 0)
    return;
  if (buffer_.waiting(experiment.id) > 0) flush();
  if (experiment.failure || buffer_.waiting(experiment.id) > 0) return;
  experiment.planning = true;
  planner_.plan(experiment.id, experiment.spec, std::move(experiment.rounds));
}

void RunningExperiments::take_planned() {
  for (RoundPlanner::Planned& planned : planner_.take_finished()) {
    Experiment* experiment = find(planned.experiment_id);
    if (!experiment) continue;  // cancelled meanwhile
    experiment->planning = false;
    experiment->rounds = std::move(planned.rounds);
    if (planned.error) {
      fail_experiment(*experiment, "planning its next round failed: " + *planned.error);
      continue;
    }
    resumed(*experiment);
    if (!experiment->failure)
      scheduler_.enqueue(planned.jobs, experiment->estimated_result_seconds);
  }
}

/// An experiment with nothing left to plan, queued, outstanding or waiting to be stored
/// is finished.
void RunningExperiments::finish() {
  for (auto it = experiments_.begin(); it != experiments_.end();) {
    Experiment& experiment = *it->second;
    if (experiment.failure || !experiment.planned() || scheduler_.queued_jobs(experiment.id) > 0 ||
        scheduler_.outstanding_jobs(experiment.id) > 0) {
      ++it;
      continue;
    }
    if (buffer_.waiting(experiment.id) > 0) flush();
    if (experiment.failure || buffer_.waiting(experiment.id) > 0) {
      ++it;
      continue;
    }
    const ExperimentStatus status =
        experiment.results_failed > 0 ? ExperimentStatus::failed : ExperimentStatus::done;
    try {
      store_.set_status(experiment.id, status);
    } catch (const std::exception& error) {
      // Every result is stored, but not that it is finished (a full disk, say): failed,
      // saying why (persist_failures stores that once it can), and a resume finishes it.
      fail_experiment(experiment, "storing its status " + std::string(storage::to_string(status)) +
                                      " failed: " + error.what());
      ++it;
      continue;
    }
    log("experiment " + std::to_string(experiment.id) + " (" + experiment.spec.name + ") " +
        std::string(storage::to_string(status)) + ": " + std::to_string(experiment.results_stored) +
        " " + spec::results_noun(experiment.spec.computation) + " stored, " +
        std::to_string(experiment.results_failed) + " failed, " +
        std::to_string(static_cast<long long>(seconds_since(experiment.since) * 1000)) + " ms");
    it = experiments_.erase(it);
  }
}

/// Fails an experiment for good, e.g. because its results cannot be stored: nothing more
/// runs for it; status shows `why` until a resume request starts it again.
void RunningExperiments::fail_experiment(Experiment& experiment, const std::string& why) {
  if (experiment.failure) return;
  log("experiment " + std::to_string(experiment.id) + " (" + experiment.spec.name +
      ") failed: " + why + "; its stored results are kept, `bikeofc resume " +
      std::to_string(experiment.id) + "` continues it");
  experiment.failure = why;
  scheduler_.drop_experiment(experiment.id);
  buffer_.discard(experiment.id);
  persist_failures();
}

/// Records failed experiments' status in the store, retried until it works (a full disk
/// may refuse that too; the experiment then shows as failed here and stays resumable).
void RunningExperiments::persist_failures() {
  for (auto& [id, experiment] : experiments_) {
    if (!experiment->failure || experiment->failure_persisted) continue;
    try {
      store_.set_status(id, ExperimentStatus::failed, *experiment->failure);
      experiment->failure_persisted = true;
    } catch (const std::exception&) {
      // Left for the next attempt.
    }
  }
}

void RunningExperiments::record_progress() {
  const auto now = Clock::now();
  for (auto& [id, experiment] : experiments_) {
    auto& progress = experiment->progress;
    if (!progress.empty() && now - progress.back().first < std::chrono::milliseconds(250)) continue;
    progress.emplace_back(now, experiment->results_stored);
    while (progress.size() > 2 && now - progress.front().first > std::chrono::seconds(10))
      progress.pop_front();
  }
}

void RunningExperiments::log_progress() const {
  for (const auto& [id, experiment] : experiments_) {
    if (experiment->failure) continue;
    log("experiment " + std::to_string(id) + ": " + std::to_string(experiment->results_stored) +
        "/" + std::to_string(experiment->results_total) + " " +
        spec::results_noun(experiment->spec.computation) + ", " +
        std::to_string(static_cast<long long>(experiment->rate())) + "/s, " +
        std::to_string(scheduler_.active_workers()) + " workers");
  }
}

void RunningExperiments::give_up(const GivenUp& given_up) {
  const Job& job = given_up.job;
  log("job failed for good after " + std::to_string(given_up.attempts) + " attempts, experiment " +
      std::to_string(job.experiment_id) + " point " + std::to_string(job.point) + " " +
      protocol::to_string(job.work) + ": " + given_up.error);
  Experiment* experiment = find(job.experiment_id);
  if (!experiment || experiment->failure) return;
  try {
    // The store keeps a failed analysis as first_trial 0, count 1 (schemas/results.sql).
    const auto* trials = std::get_if<protocol::TrialRange>(&job.work);
    store_.record_failed_job(job.experiment_id, job.point, trials ? trials->first_trial : 0,
                             protocol::result_count(job.work), given_up.error);
  } catch (const std::exception& store_error) {
    // Unrecorded, the job would be missing without a reason (and the experiment would run
    // on with every later record failing too, a full disk saying nothing): it fails,
    // saying why, and `bikeofc resume` runs the job again.
    fail_experiment(*experiment,
                    std::string("recording a failed job failed: ") + store_error.what());
    return;
  }
  experiment->results_failed += protocol::result_count(job.work);
}

void RunningExperiments::flush() {
  for (const FlushResult& flushed : buffer_.flush()) {
    Experiment* experiment = find(flushed.experiment_id);
    if (!experiment) continue;
    experiment->results_stored += flushed.stored;
    if (flushed.stored > 0) resumed(*experiment);
    if (flushed.failure) {
      fail_experiment(*experiment, "storing " + std::to_string(flushed.attempted) +
                                       " results failed: " + *flushed.failure);
    }
  }
}

std::string RunningExperiments::cancel(std::int64_t id) {
  Experiment* experiment = find(id);
  if (!experiment || experiment->failure) {
    const auto row = store_.experiment(id);
    if (!row) throw std::invalid_argument("no experiment " + std::to_string(id));
    throw std::invalid_argument(
        "experiment " + std::to_string(id) + " is " +
        std::string(storage::to_string(experiment ? ExperimentStatus::failed : row->status)) +
        ", not running");
  }
  flush();
  scheduler_.drop_experiment(id);
  buffer_.discard(id);
  store_.set_status(id, ExperimentStatus::cancelled);
  const std::int64_t done = experiment->results_stored;
  const std::string results = spec::results_noun(experiment->spec.computation);
  // Outstanding jobs finish on their workers; their results are refused on arrival.
  experiments_.erase(id);
  return json{{"cancelled", id},
              {storage::progress_key::results, results},
              {storage::progress_key::results_done, done}}
      .dump();
}

std::string RunningExperiments::resume(std::int64_t id) {
  if (Experiment* live = find(id); live && !live->failure) {
    throw std::invalid_argument("experiment " + std::to_string(id) + " is running already");
  }
  const auto row = store_.experiment(id);
  if (!row) throw std::invalid_argument("no experiment " + std::to_string(id));
  if (row->status == ExperimentStatus::done) {
    throw std::invalid_argument("experiment " + std::to_string(id) + " is done");
  }
  if (row->status == ExperimentStatus::accepting) {
    throw std::invalid_argument("experiment " + std::to_string(id) + " was never accepted");
  }
  experiments_.erase(id);
  store_.set_status(
      id, ExperimentStatus::queued);  // throws if the disk is still full: say so, change nothing
  auto stored = *store_.experiment(id);
  start_experiment(stored);
  return json{{"resumed", id},
              {storage::progress_key::results, spec::results_noun(stored.computation)},
              {storage::progress_key::results_done, stored.results_done},
              {storage::progress_key::results_total, stored.results_total}}
      .dump();
}

}  // namespace bikeofc::coordinator
